// GTAO on rate grids (issue 28): each rate's samples are the CPU reference
// GTAO at the render pixels they stand for, with the noise of the sample's
// own grid position (reference::gtaoReferenceAt); on tiles that are all full
// rate the chain equals the render resolution's bit for bit.
#include <gtest/gtest.h>
#include <cstring>
#include <vector>

#include "engine/graph/executor.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/reference/gtao_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};

foveation::DisplayGeometry display() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 344.0, kSize, kSize);
}

class GtaoRateGrid : public ::testing::Test {
 protected:
  // The node's final AO and, on rate grids, each rate's raw AO.
  struct Frame {
    std::vector<float> ao;
    std::array<std::vector<float>, 3> raw;
  };
  Frame render(const GdSsaoSettings& settings, const foveation::AoRateTiles* tiles = nullptr) {
    Frame frame;
    graph::RenderGraph graph(kSize);
    GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                        .normals = graph.importTexture("normals", gbuffer->normals),
                        .projection = g.projection,
                        .gaze = {.positionPx = {40.0, 100.0}, .valid = true},
                        .display = display()};
    inputs.rateTiles = tiles;
    auto added = addGdSsaoPass(graph, shaders, inputs, settings);
    EXPECT_TRUE(added) << added.error().message;
    if (!added) return frame;
    graph.markOutput(added->ao);
    for (const graph::Texture& raw : added->rawPerRate)
      if (raw.valid()) graph.markOutput(raw);
    EXPECT_TRUE(graph.compile(executor.limits()));
    EXPECT_TRUE(graph.execute(executor));
    frame.ao = graph.outputTexture(added->ao).readFloats();
    for (std::size_t i = 0; i < 3; ++i)
      if (added->rawPerRate[i].valid())
        frame.raw[i] = graph.outputTexture(added->rawPerRate[i]).readFloats();
    return frame;
  }

  test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  std::optional<test::GBufferTextures> gbuffer = test::uploadGBuffer(g);
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

GdSsaoSettings gtao(AoMode mode, int rate) {
  GdSsaoSettings s;
  s.estimator = AoEstimator::gtao;
  s.mode = mode;
  s.rate = rate;
  return s;
}

// The render pixel (GL rows) sample (i, j) of `rate` stands for, as
// ao_rate_tiles.glsl places it (written out here, not taken from the code
// under test: columns from the left, rows laid from the top).
glm::ivec2 representative(glm::ivec2 sample, int rate) {
  const int rows = (kSize.y + rate - 1) / rate;
  const glm::ivec2 offset(rate / 2, kSize.y - 1 - rate * (rows - 1) - rate / 2);
  return glm::clamp(sample * rate + offset, glm::ivec2(0), kSize - 1);
}

TEST_F(GtaoRateGrid, EachRatesSamplesAreTheCpuReferenceAtTheirPixels) {
  ASSERT_TRUE(gbuffer);
  for (int rate : {2, 4}) {
    const Frame frame = render(gtao(AoMode::full, rate));
    const std::size_t level = rate == 2 ? 1 : 2;
    const glm::ivec2 grid = (kSize + (rate - 1)) / rate;
    ASSERT_EQ(frame.raw[level].size(), static_cast<std::size_t>(grid.x * grid.y)) << rate;
    std::vector<reference::GtaoSampleAt> samples;
    for (int j = 0; j < grid.y; ++j)
      for (int i = 0; i < grid.x; ++i)
        samples.push_back({.pixel = representative({i, j}, rate), .noisePixel = {i, j}});
    const GdSsaoSettings defaults;
    reference::GtaoReferenceSettings ref;
    ref.radiusM = defaults.radiusM;
    ref.falloffFraction = defaults.gtao.falloffFraction;
    ref.thicknessBlend = defaults.gtao.thicknessBlend;
    ref.thicknessM = defaults.gtao.thicknessM;
    ref.sampleCount = defaults.foveation.maxSamples;
    auto cpu = reference::gtaoReferenceAt(test::view(g), g.projection, ref, samples);
    ASSERT_TRUE(cpu) << cpu.error().message;
    const test::Difference d = test::compare(frame.raw[level], *cpu);
    std::printf("GTAO at rate %d vs CPU reference: max |diff| %.5f, mean %.2e, %.3f%% over 1/255\n",
                rate, d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    // gd_ssao_test.cpp's bounds for GTAO: at most 4 of 32,400 values over
    // 1/255 (here as a share of the grid's), mean <= 1.5e-4.
    EXPECT_LE(d.shareOver1Of255, 4.0 / (kSize.x * kSize.y));
    EXPECT_LE(d.mean, 1.5e-4);
    double darkest = 1.0;
    for (double v : *cpu) darkest = std::min(darkest, v);
    EXPECT_LT(darkest, 0.7) << "the corner's creases occlude";
  }
}

TEST_F(GtaoRateGrid, OnFullRateTilesItIsTheRenderResolutionsChainBitForBit) {
  ASSERT_TRUE(gbuffer);
  const foveation::AoRateTiles tiles = foveation::uniformAoRateTiles(kSize, 1);
  for (AoMode mode : {AoMode::full, AoMode::gaze}) {
    const Frame atRenderSize = render(gtao(mode, 1));
    const Frame onTiles = render(gtao(mode, 1), &tiles);
    ASSERT_EQ(atRenderSize.ao.size(), static_cast<std::size_t>(kSize.x * kSize.y));
    ASSERT_EQ(onTiles.ao.size(), atRenderSize.ao.size());
    EXPECT_EQ(std::memcmp(onTiles.ao.data(), atRenderSize.ao.data(),
                          atRenderSize.ao.size() * sizeof(float)),
              0)
        << aoModeName(mode);
  }
}

}  // namespace
}  // namespace fovea::passes
