// The GPU's per-pixel sample budget (shaders/include/foveation.glsl) against
// the C++ one (foveation::sampleCountAt): equal integers at every pixel, for
// many gazes, displays, resolutions and settings. Maps are rendered as
// 256 x 256 tiles of the full display so the tests stay small.
#include <cstring>

#include <gtest/gtest.h>

#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/fullscreen_triangle.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::foveation {
namespace {

constexpr int kTile = 256;

struct Case {
  std::string name;
  DisplayGeometry display;
  FoveationSettings settings;
  glm::dvec2 gazePx;
};

std::vector<Case> cases() {
  const DisplayGeometry paper = DisplayGeometry::paper();
  const auto laptop = *DisplayGeometry::make(34.5, 19.4, 50.0, {1920, 1080}, {1920, 1080});
  const auto uhd = *DisplayGeometry::make(60.0, 33.75, 70.0, {3840, 2160}, {3840, 2160});
  const auto odd = *DisplayGeometry::make(40.0, 30.0, 55.0, {1000, 750}, {997, 743});
  std::vector<Case> all;
  for (const auto& [name, display] : std::vector<std::pair<std::string, DisplayGeometry>>{
           {"paper", paper}, {"laptop", laptop}, {"uhd", uhd}, {"odd", odd}}) {
    const glm::dvec2 size(display.renderPx);
    const std::vector<std::pair<std::string, glm::dvec2>> gazes = {
        {"centre", size * 0.5},
        {"paper-fig4", glm::dvec2(1000.0, 500.0) * size / glm::dvec2(1920.0, 1080.0)},
        {"top-left", {0.0, 0.0}},
        {"bottom-right", size},
        {"off-screen left", {-0.3 * size.x, 0.4 * size.y}},
        {"off-screen below", {0.7 * size.x, 1.5 * size.y}}};
    for (const auto& [gazeName, gaze] : gazes) {
      all.push_back({name + ", " + gazeName + ", s=1", display, {}, gaze});
      all.push_back({name + ", " + gazeName + ", s=1.5, 4..64", display, {4, 64, 1.5}, gaze});
    }
  }
  all.push_back({"paper, s=2, Nmin=Nmax=8", paper, {8, 8, 2.0}, {640.0, 360.0}});
  return all;
}

// Tiles: one on the gaze (clamped into the display), and the four corners.
std::vector<glm::ivec2> tileOrigins(const Case& c) {
  const glm::ivec2 size = c.display.renderPx;
  const glm::ivec2 last = glm::max(size - kTile, glm::ivec2(0));
  const glm::ivec2 onGaze = glm::clamp(glm::ivec2(c.gazePx) - kTile / 2, glm::ivec2(0), last);
  return {onGaze, {0, 0}, {last.x, 0}, {0, last.y}, last};
}

class SampleCountMap : public ::testing::Test {
 protected:
  void SetUp() override {
    auto program = shaders.program(
        gpu::fullscreenProgram("sample_count_map", "foveation/sample_count_map.frag"));
    ASSERT_TRUE(program) << program.error().message;
    mapProgram = *program;
    auto created =
        gpu::Texture2D::create("sample count tile", {kTile, kTile, gpu::TextureFormat::r32ui});
    ASSERT_TRUE(created);
    target = std::make_unique<gpu::Texture2D>(std::move(*created));
    auto fb = gpu::Framebuffer::create("sample count tile", {target.get()}, nullptr);
    ASSERT_TRUE(fb);
    framebuffer = std::make_unique<gpu::Framebuffer>(std::move(*fb));
  }

  // The GPU's counts for the tile, rows top-down like the CPU's.
  std::vector<std::uint32_t> renderTile(const SampleBudget& budget, glm::ivec2 origin) {
    framebuffer->bind();
    passes::setFoveationUniforms(*mapProgram, budget);
    mapProgram->set("tileOriginPx", origin);
    mapProgram->set("tileHeightPx", static_cast<float>(kTile));
    mapProgram->use();
    triangle.draw();
    const auto bytes = target->readBytes();
    std::vector<std::uint32_t> bottomUp(bytes.size() / 4);
    std::memcpy(bottomUp.data(), bytes.data(), bytes.size());
    std::vector<std::uint32_t> topDown(bottomUp.size());
    for (int row = 0; row < kTile; ++row)
      std::memcpy(&topDown[static_cast<size_t>(row * kTile)],
                  &bottomUp[static_cast<size_t>((kTile - 1 - row) * kTile)], kTile * 4);
    return topDown;
  }

  gpu::ShaderLibrary shaders;
  const gpu::Program* mapProgram = nullptr;
  std::unique_ptr<gpu::Texture2D> target;
  std::unique_ptr<gpu::Framebuffer> framebuffer;
  gpu::FullscreenTriangle triangle;
};

TEST_F(SampleCountMap, GpuEqualsCpuAtEveryPixel) {
  long comparedPixels = 0;
  int distinctCountsSeen = 0;
  std::vector<bool> seen(65, false);
  for (const Case& c : cases()) {
    const SampleBudget budget = makeSampleBudget(c.display, c.gazePx, c.settings);
    for (const glm::ivec2 origin : tileOrigins(c)) {
      const auto gpuCounts = renderTile(budget, origin);
      int mismatches = 0;
      for (int y = 0; y < kTile; ++y)
        for (int x = 0; x < kTile; ++x) {
          const int cpu = sampleCountAt(budget, origin.x + x, origin.y + y);
          const auto gpuValue = static_cast<int>(gpuCounts[static_cast<size_t>(y * kTile + x)]);
          seen[static_cast<size_t>(cpu)] = true;
          ++comparedPixels;
          if (gpuValue != cpu && mismatches++ < 3)
            ADD_FAILURE() << c.name << ", tile (" << origin.x << ", " << origin.y << "), pixel ("
                          << origin.x + x << ", " << origin.y + y << "): GPU " << gpuValue
                          << ", CPU " << cpu;
        }
      EXPECT_EQ(mismatches, 0) << c.name;
    }
  }
  for (bool s : seen) distinctCountsSeen += s;
  std::printf("compared %ld pixels; %d distinct sample counts occurred\n", comparedPixels,
              distinctCountsSeen);
  int fewest = 0;
  while (!seen[static_cast<size_t>(fewest)]) ++fewest;
  std::printf("fewest samples anywhere: %d\n", fewest);
  // The cases must exercise the range, not one constant map. Nmin itself is
  // not reached on these displays: fc(E)/f_d stays above ~0.2 out to 40°.
  EXPECT_TRUE(seen[32] && seen[64] && seen[8]);
  EXPECT_LE(fewest, 9);
  EXPECT_GE(distinctCountsSeen, 40);
}

}  // namespace
}  // namespace fovea::foveation
