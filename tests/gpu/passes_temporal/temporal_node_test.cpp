// Temporal accumulation as part of the GD-SSAO node (GdSsaoSettings::
// temporal, issue 16 items 2-3): over frames of a still camera the white
// spot stays full mode's, the periphery converges towards full-32, the new
// fovea after a 20° gaze jump has full quality in its first frame, and what
// cannot run is refused. The pass itself: ao_temporal_test.cpp.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/core/parallel.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/ao_plan.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/reference/converged_ssao.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};
constexpr glm::ivec2 kWideSize{640, 160};
// Near the blur's reach of a pixel with fewer samples, a white-spot pixel
// may differ; 8 px is more than the blur's radius.
constexpr int kBlurMarginPx = 8;

// 1/60° pixels seen from 808 cm (as the multi-rate tests'): the periphery
// has N below Nmax and half-rate tiles.
foveation::DisplayGeometry farDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 808.0, kSize, kSize);
}

// 51 cm across at 65 cm, 640 px: about 0.07° a pixel, so a 20° jump stays
// on the picture and the white spot (about 12° across) leaves a periphery.
foveation::DisplayGeometry wideDisplay() {
  return *foveation::DisplayGeometry::make(51.0, 12.75, 65.0, kWideSize, kWideSize);
}

GdSsaoSettings hemisphere(AoMode mode, bool temporal) {
  GdSsaoSettings s;
  s.estimator = AoEstimator::hemisphere;
  s.mode = mode;
  s.temporal.enabled = temporal;
  return s;
}

// GL-row pixels whose whole blur neighbourhood has N = Nmax for `gazePx`.
std::vector<bool> whiteSpotInterior(const foveation::DisplayGeometry& display, glm::dvec2 gazePx) {
  const glm::ivec2 size = display.renderPx;
  const auto budget = foveation::makeSampleBudget(display, gazePx, {});
  std::vector<bool> inside(static_cast<std::size_t>(size.x * size.y), false);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      bool all = true;
      for (int dy = -kBlurMarginPx; dy <= kBlurMarginPx && all; ++dy)
        for (int dx = -kBlurMarginPx; dx <= kBlurMarginPx && all; ++dx) {
          const int sx = std::clamp(x + dx, 0, size.x - 1), sy = std::clamp(y + dy, 0, size.y - 1);
          all = foveation::sampleCountAt(budget, sx, sy) == budget.maxSamples;
        }
      // sampleCountAt counts rows from the top; the read-back from the bottom.
      inside[static_cast<std::size_t>((size.y - 1 - y) * size.x + x)] = all;
    }
  return inside;
}

class TemporalNode : public ::testing::Test {
 protected:
  // One frame: the node with `settings` (its history kept in `history`)
  // and, in the same graph, full mode without accumulation.
  struct Frame {
    std::vector<float> ao, full;
    GdSsaoOutputs outputs;
  };
  // The scene at `size` on `display` (the far display at kSize by default).
  void use(glm::ivec2 size, const foveation::DisplayGeometry& shown) {
    g = test::rayCast(test::boxCornerScene(), size);
    gbuffer = test::uploadGBuffer(g);
    display = shown;
  }

  Frame render(const GdSsaoSettings& settings, glm::dvec2 gazePx) {
    Frame frame;
    graph::RenderGraph graph(g.size);
    const GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                              .normals = graph.importTexture("normals", gbuffer->normals),
                              .projection = g.projection,
                              .gaze = {.positionPx = gazePx, .valid = true},
                              .display = display,
                              .view = glm::mat4(1.0f),
                              .history = &history};
    auto node = addGdSsaoPass(graph, shaders, inputs, settings);
    auto full = addGdSsaoPass(graph, shaders, inputs, hemisphere(AoMode::full, false));
    EXPECT_TRUE(node && full) << (node ? full.error().message : node.error().message);
    if (!node || !full) return frame;
    graph.markOutput(node->ao);
    graph.markOutput(full->ao);
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    frame.ao = graph.outputTexture(node->ao).readFloats();
    frame.full = graph.outputTexture(full->ao).readFloats();
    frame.outputs = *node;
    return frame;
  }

  test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  std::optional<test::GBufferTextures> gbuffer = test::uploadGBuffer(g);
  foveation::DisplayGeometry display = farDisplay();
  AoHistory history;
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

// RMS of (a − b) where `where` is true (or everywhere where it is empty).
template <class A, class B>
double rmsDifference(const std::vector<A>& a, const std::vector<B>& b,
                     const std::vector<bool>& where) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (where.empty() || where[i])
      sum += (double(a[i]) - double(b[i])) * (double(a[i]) - b[i]), ++n;
  return n ? std::sqrt(sum / n) : 0.0;
}

TEST_F(TemporalNode, AStillCameraKeepsTheWhiteSpotInEveryFrame) {
  use(kWideSize, wideDisplay());
  ASSERT_TRUE(gbuffer);
  const glm::dvec2 gaze{160.0, 80.0};
  const std::vector<bool> spot = whiteSpotInterior(display, gaze);
  ASSERT_GT(std::count(spot.begin(), spot.end(), true), 200);
  for (int f = 0; f < 4; ++f) {
    const Frame frame = render(hemisphere(AoMode::gaze, true), gaze);
    ASSERT_EQ(frame.ao.size(), spot.size());
    EXPECT_TRUE(frame.outputs.historyWeight.valid());
    // Full mode's, history or not, whatever the frame index.
    EXPECT_EQ(rmsDifference(frame.ao, frame.full, spot), 0.0) << "frame " << f;
  }
}

TEST_F(TemporalNode, FewSamplesAFrameAddUpOverFrames) {
  // Four samples a pixel, uniform, accumulated up to 32 (the kernel then
  // holds 32, walked 4 at a time): the uniform temporal alternative, and
  // what the periphery's few samples do under a gaze.
  ASSERT_TRUE(gbuffer);
  GdSsaoSettings four = hemisphere(AoMode::full, true);
  four.foveation.maxSamples = 4;
  four.foveation.minSamples = 2;
  four.temporal.historySamples = 32;
  AoHistory planned;
  GdSsaoInputs inputs;
  inputs.history = &planned;
  auto plan = planAo(inputs, four, {240, 135});
  ASSERT_TRUE(plan) << plan.error().message;
  EXPECT_EQ(plan->ssao.kernelSize, 32);
  // What accumulation converges towards: SSAO over 128 kernel samples,
  // blurred, on the CPU (the bench's converged reference, fewer samples).
  const GdSsaoSettings defaults;
  auto converged = reference::convergedSsao(
      test::view(g), g.projection,
      {.radiusM = defaults.radiusM,
       .biasM = defaults.ssao.biasM,
       .biasDepthFactor = defaults.ssao.biasDepthFactor,
       .sampleCount = 128,
       .perPixelSampleCount = {}},
      {.relativeDepthThreshold = defaults.blurSettings.relativeDepthThreshold,
       .normalThresholdDeg = defaults.blurSettings.normalThresholdDeg},
      core::hardwareThreads());
  ASSERT_TRUE(converged) << converged.error().message;
  double first = 0.0, last = 0.0, full = 0.0;
  for (int f = 0; f < 12; ++f) {
    const Frame frame = render(four, {120.0, 67.0});
    ASSERT_EQ(frame.ao.size(), converged->size());
    (f == 0 ? first : last) = rmsDifference(frame.ao, *converged, {});
    full = rmsDifference(frame.full, *converged, {});
  }
  // From 4 samples' noise towards full-32's error (the cap).
  std::printf("four samples accumulated: RMSE vs converged %.5f -> %.5f (full-32 %.5f)\n", first,
              last, full);
  EXPECT_LT(last, 0.8 * first) << first << " -> " << last << ", full-32 " << full;
  EXPECT_LT(last, 1.5 * full) << first << " -> " << last << ", full-32 " << full;
}

TEST_F(TemporalNode, TheNewFoveaAfterATwentyDegreeJumpHasFullQualityAtOnce) {
  use(kWideSize, wideDisplay());
  ASSERT_TRUE(gbuffer);
  const glm::dvec2 before{40.0, 80.0}, after{340.0, 80.0};
  ASSERT_GT(display.eccentricityDeg(before, after), 20.0);
  for (int f = 0; f < 6; ++f) render(hemisphere(AoMode::gaze, true), before);
  const Frame jumped = render(hemisphere(AoMode::gaze, true), after);
  const std::vector<bool> spot = whiteSpotInterior(display, after);
  // The new fovea was periphery before the jump: its budget rose.
  const auto old = foveation::makeSampleBudget(display, before, {});
  EXPECT_LT(foveation::sampleCountAt(old, 340, 80), old.maxSamples);
  ASSERT_GT(std::count(spot.begin(), spot.end(), true), 200);
  double worst = 0.0;
  for (std::size_t i = 0; i < spot.size(); ++i)
    if (spot[i]) worst = std::max(worst, double(std::abs(jumped.ao[i] - jumped.full[i])));
  EXPECT_LE(worst, 1.0 / 255.0);
}

TEST_F(TemporalNode, MultiRateWithAccumulationKeepsItsWhiteSpot) {
  ASSERT_TRUE(gbuffer);
  const glm::dvec2 gaze{120.0, 67.0};
  const std::vector<bool> spot = whiteSpotInterior(display, gaze);
  for (int f = 0; f < 3; ++f) {
    const Frame frame = render(hemisphere(AoMode::multirate, true), gaze);
    ASSERT_EQ(frame.ao.size(), spot.size());
    EXPECT_TRUE(frame.outputs.rateTiles.valid());
    EXPECT_GT(
        frame.outputs.rateTileClasses.countTiles(2) + frame.outputs.rateTileClasses.countTiles(4),
        0);
    EXPECT_EQ(rmsDifference(frame.ao, frame.full, spot), 0.0) << "frame " << f;
    EXPECT_TRUE(std::all_of(frame.ao.begin(), frame.ao.end(),
                            [](float v) { return v >= 0.0f && v <= 1.0f; }));
  }
}

TEST_F(TemporalNode, WhatCannotRunIsRefused) {
  ASSERT_TRUE(gbuffer);
  graph::RenderGraph graph(g.size);
  GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                      .normals = graph.importTexture("normals", gbuffer->normals),
                      .projection = g.projection,
                      .gaze = {.positionPx = {60.0, 60.0}, .valid = true},
                      .display = display};
  auto refused = addGdSsaoPass(graph, shaders, inputs, hemisphere(AoMode::gaze, true));
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message,
            "GD-SSAO: temporal accumulation needs the view's AoHistory "
            "(GdSsaoInputs::history), found none");
  inputs.history = &history;
  GdSsaoSettings s = hemisphere(AoMode::multirate, true);
  s.temporal.frameSampleDivisor = 0;
  refused = addGdSsaoPass(graph, shaders, inputs, s);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "GD-SSAO: frame sample divisor 0; expected 1 (off) or more");
}

}  // namespace
}  // namespace fovea::passes
