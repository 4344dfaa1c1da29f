// The foveation debug views through the render graph: the ROI mask against
// the double-precision model, the heat map's ramp and ring lines, the gaze
// overlay, and culling of views no output uses.
#include <gtest/gtest.h>

#include "engine/foveation/gd_csf.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/foveation_views.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

using foveation::DisplayGeometry;

// A 240 x 135 picture whose pixels span 1/60° (24 x 13.5 cm seen from
// 344 cm): f_d = 30 cpd, so the white spot (fc >= f_d, E <= 1.36°) is a part
// of the picture (±2°) and n falls to ~0.7 at its far corner.
DisplayGeometry smallDisplay() {
  return *DisplayGeometry::make(24.0, 13.5, 344.0, {240, 135}, {240, 135});
}

struct Rgba {
  std::uint8_t r, g, b, a;
};

// Pixel (x, y) with y top-down.
Rgba at(const std::vector<std::byte>& bytes, int width, int height, int x, int y) {
  const size_t i =
      (static_cast<size_t>(height - 1 - y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
      4;
  return {std::to_integer<std::uint8_t>(bytes[i]), std::to_integer<std::uint8_t>(bytes[i + 1]),
          std::to_integer<std::uint8_t>(bytes[i + 2]), std::to_integer<std::uint8_t>(bytes[i + 3])};
}

class FoveationViews : public ::testing::Test {
 protected:
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

TEST_F(FoveationViews, RoiMaskIsNOfEccentricity) {
  const DisplayGeometry display = smallDisplay();
  const glm::dvec2 gaze(150.0, 50.0);
  const foveation::FoveationSettings settings;
  const auto budget = foveation::makeSampleBudget(display, gaze, settings);
  graph::RenderGraph frame(display.renderPx);
  auto mask = addRoiMaskPass(frame, shaders, budget);
  ASSERT_TRUE(mask) << mask.error().message;
  frame.markOutput(*mask);
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_TRUE(frame.execute(executor));
  const auto bytes = frame.outputTexture(*mask).readBytes();
  const double fd = foveation::displayLimitCpd(display);
  int white = 0, worst = 0;
  for (int y = 0; y < 135; ++y)
    for (int x = 0; x < 240; ++x) {
      const double n = foveation::normalizedResolution(
          display.eccentricityDeg({x + 0.5, y + 0.5}, gaze), fd, settings.scale);
      const int expected = static_cast<int>(std::lround(n * 255.0));
      const int got = at(bytes, 240, 135, x, y).r;
      worst = std::max(worst, std::abs(got - expected));
      white += got == 255;
    }
  std::printf("roi mask: %d white pixels, worst difference %d/255\n", white, worst);
  EXPECT_LE(worst, 1);
  EXPECT_GT(white, 0);
  EXPECT_LT(white, 240 * 135);
  EXPECT_EQ(at(bytes, 240, 135, 150, 50).r, 255);
}

TEST_F(FoveationViews, HeatMapRampsFromNminToNmaxWithRingLines) {
  const DisplayGeometry display = smallDisplay();
  const auto budget = foveation::makeSampleBudget(display, {120.0, 67.0}, {});
  graph::RenderGraph frame(display.renderPx);
  auto counts = addSampleCountMapPass(frame, shaders, budget);
  ASSERT_TRUE(counts);
  auto heat = addSampleHeatMapPass(frame, shaders, *counts, 2, 32);
  ASSERT_TRUE(heat);
  frame.markOutput(*heat);
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_TRUE(frame.execute(executor));
  const auto bytes = frame.outputTexture(*heat).readBytes();
  // N = 32 at the gaze: the ramp's red end (0.85, 0.1, 0.1).
  const Rgba centre = at(bytes, 240, 135, 120, 67);
  EXPECT_NEAR(centre.r, 217, 1);
  EXPECT_NEAR(centre.g, 26, 1);
  // A count change between neighbours draws a dark line: find one on the row.
  int lines = 0;
  for (int x = 0; x + 1 < 240; ++x)
    if (foveation::sampleCountAt(budget, x, 67) != foveation::sampleCountAt(budget, x + 1, 67))
      lines += at(bytes, 240, 135, x, 67).r < 0.4 * 255 && at(bytes, 240, 135, x, 67).g < 0.4 * 255;
  EXPECT_GT(lines, 0);
}

TEST_F(FoveationViews, GazeOverlayDrawsARingAndLeavesTheRest) {
  auto image = gpu::Texture2D::create("grey", {200, 100, gpu::TextureFormat::rgba8});
  ASSERT_TRUE(image);
  std::vector<std::byte> grey(200 * 100 * 4, std::byte{100});
  image->upload(grey);
  graph::RenderGraph frame({200, 100});
  graph::Texture imported = frame.importTexture("image", *image);
  auto overlaid = addGazeOverlayPass(frame, shaders, imported, {60.0, 30.0});
  ASSERT_TRUE(overlaid);
  frame.markOutput(*overlaid);
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_TRUE(frame.execute(executor));
  const auto bytes = frame.outputTexture(*overlaid).readBytes();
  // Ring radius max(6, 1.5% of 100) = 6 px: (66, 30) is on it.
  const Rgba ring = at(bytes, 200, 100, 66, 30);
  EXPECT_GT(ring.r, 200);
  EXPECT_LT(ring.g, 120);
  const Rgba far = at(bytes, 200, 100, 150, 80);
  EXPECT_EQ(far.r, 100);
  EXPECT_EQ(far.g, 100);
  const Rgba inside = at(bytes, 200, 100, 60, 30);
  EXPECT_EQ(inside.r, 100) << "the ring is hollow: the gazed-at spot stays visible";
}

TEST_F(FoveationViews, UnusedViewsAreCulledAndMismatchedBudgetsRejected) {
  const DisplayGeometry display = smallDisplay();
  const auto budget = foveation::makeSampleBudget(display, {120.0, 67.0}, {});
  graph::RenderGraph frame(display.renderPx);
  auto counts = addSampleCountMapPass(frame, shaders, budget);
  auto mask = addRoiMaskPass(frame, shaders, budget);
  ASSERT_TRUE(counts && mask);
  frame.markOutput(*mask);
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_EQ(frame.compiled().culled.size(), 1u);
  EXPECT_EQ(frame.compiled().culled[0].name, "sample count map");

  graph::RenderGraph wrongSize({100, 100});
  auto rejected = addRoiMaskPass(wrongSize, shaders, budget);
  ASSERT_FALSE(rejected);
  EXPECT_NE(
      rejected.error().message.find("budget is for 240x135 pixels but the graph renders 100x100"),
      std::string::npos);
}

}  // namespace
}  // namespace fovea::passes
