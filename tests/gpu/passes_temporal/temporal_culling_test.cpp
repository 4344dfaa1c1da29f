// The AO history as a graph resource (issue 29 item 2): a view that shows no
// AO culls the whole AO chain, reprojection and temporal pass included, and
// leaves the history as it was; a view that shows the AO runs the chain and
// the graph advances the history exactly once per executed frame, after the
// frame. And the chain's time is the sum of the passes tagged with its kinds,
// on a real executed graph (issue 29 item 6).
#include <gtest/gtest.h>
#include <algorithm>
#include <string>
#include <vector>

#include "engine/graph/executor.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{160, 90};

struct Variant {
  const char* name;
  GdSsaoSettings settings;
};

// Temporal accumulation in the two shapes the chain takes: at the render
// size with a frame sample divisor (reprojection before the estimator), and
// on rate grids (rate tiles, per-rate SSAO and blur, upsampling).
std::vector<Variant> variants() {
  GdSsaoSettings gaze;
  gaze.estimator = AoEstimator::hemisphere;
  gaze.mode = AoMode::gaze;
  gaze.temporal.enabled = true;
  gaze.temporal.frameSampleDivisor = 2;
  GdSsaoSettings multirate = gaze;
  multirate.mode = AoMode::multirate;
  multirate.temporal.frameSampleDivisor = 1;
  return {{"gaze, frame sample divisor 2", gaze}, {"multirate", multirate}};
}

struct Pass {
  std::string name;
  graph::PassKind kind;
};

class TemporalCulling : public ::testing::Test {
 protected:
  struct Frame {
    std::vector<Pass> ran, culled;  // ran: empty when not executed
    gpu::FrameTimings timings;
  };

  // One frame of the node; the graph's one output is its AO, or the sample
  // heat map (a debug view that shows no AO). Executed unless told not to.
  Frame render(const GdSsaoSettings& settings, bool showAo, bool execute = true) {
    Frame frame;
    graph::RenderGraph graph(kSize);
    const GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                              .normals = graph.importTexture("normals", gbuffer->normals),
                              .projection = g.projection,
                              .gaze = {.positionPx = {40.0, 30.0}, .valid = true},
                              .display = display,
                              .view = glm::mat4(1.0f),
                              .history = &history};
    auto node = addGdSsaoPass(graph, shaders, inputs, settings);
    EXPECT_TRUE(node) << (node ? "" : node.error().message);
    if (!node) return frame;
    if (showAo) {
      graph.markOutput(node->ao);
    } else {
      auto heat = addSampleHeatMapPass(graph, shaders, node->samples, settings.foveation.minSamples,
                                       settings.foveation.maxSamples);
      EXPECT_TRUE(heat) << (heat ? "" : heat.error().message);
      if (!heat) return frame;
      graph.markOutput(*heat);
    }
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    if (!compiled) return frame;
    for (const auto& c : graph.compiled().culled)
      frame.culled.push_back({c.name, graph.passKind(c.pass)});
    if (!execute) return frame;
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    executor.timer().finish();
    frame.timings = executor.timings();
    // What ran, as the timer saw it (its names and kind tags).
    for (const gpu::PassTiming& pass : frame.timings.passes)
      frame.ran.push_back({pass.name, graph::passKindOf(pass)});
    return frame;
  }

  test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  std::optional<test::GBufferTextures> gbuffer = test::uploadGBuffer(g);
  // 1/60° pixels seen from far: a periphery with N below Nmax and half-rate tiles.
  foveation::DisplayGeometry display =
      *foveation::DisplayGeometry::make(16.0, 9.0, 808.0, kSize, kSize);
  AoHistory history;
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

bool hasPass(const std::vector<Pass>& passes, const std::string& name) {
  return std::any_of(passes.begin(), passes.end(), [&](const Pass& p) { return p.name == name; });
}
bool anyAoChainPass(const std::vector<Pass>& passes) {
  return std::any_of(passes.begin(), passes.end(),
                     [](const Pass& p) { return graph::isAoChainKind(p.kind); });
}

TEST_F(TemporalCulling, AViewThatShowsNoAoCullsTheWholeChainAndLeavesTheHistory) {
  ASSERT_TRUE(gbuffer);
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.name);
    for (int f = 0; f < 2; ++f) {
      const Frame frame = render(v.settings, /*showAo=*/false);
      // Only the budget's sample map and the view run.
      ASSERT_EQ(frame.ran.size(), 2u);
      EXPECT_EQ(frame.ran[0].name, "sample count map");
      EXPECT_EQ(frame.ran[1].name, "sample heat map");
      EXPECT_FALSE(anyAoChainPass(frame.ran));
      EXPECT_TRUE(hasPass(frame.culled, "ao input"));
      EXPECT_TRUE(hasPass(frame.culled, "ao temporal"));
      if (v.settings.mode == AoMode::gaze) {
        EXPECT_TRUE(hasPass(frame.culled, "ao reproject"));
        EXPECT_TRUE(hasPass(frame.culled, "ssao"));
        EXPECT_TRUE(hasPass(frame.culled, "ao blur"));
      } else {
        EXPECT_TRUE(hasPass(frame.culled, "ao rate tiles"));
        EXPECT_TRUE(hasPass(frame.culled, "ao upsample"));
      }
      EXPECT_EQ(aoChainMs(frame.timings), std::nullopt);
      // Nothing wrote the history, so the graph did not advance it.
      EXPECT_EQ(history.frameIndex(), 0u);
      EXPECT_FALSE(history.valid());
    }
  }
}

TEST_F(TemporalCulling, AViewThatShowsTheAoKeepsTheChainAndAdvancesTheHistoryOncePerFrame) {
  ASSERT_TRUE(gbuffer);
  std::uint32_t frames = 0;
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.name);
    for (int f = 0; f < 3; ++f) {
      const Frame frame = render(v.settings, /*showAo=*/true);
      EXPECT_TRUE(hasPass(frame.ran, "ao temporal"));
      if (v.settings.mode == AoMode::gaze) {
        EXPECT_TRUE(hasPass(frame.ran, "ao reproject"));
      }
      EXPECT_FALSE(anyAoChainPass(frame.culled));
      EXPECT_EQ(history.frameIndex(), ++frames) << "frame " << f;
      EXPECT_TRUE(history.valid());
    }
    // Built and compiled but not executed: the history stays where it was.
    render(v.settings, /*showAo=*/true, /*execute=*/false);
    EXPECT_EQ(history.frameIndex(), frames);
    // A frame without the AO in between neither advances nor drops it.
    render(v.settings, /*showAo=*/false);
    EXPECT_EQ(history.frameIndex(), frames);
    EXPECT_TRUE(history.valid());
  }
}

TEST_F(TemporalCulling, TheChainsTimeIsTheSumOfThePassesTaggedWithItsKinds) {
  ASSERT_TRUE(gbuffer);
  for (const Variant& v : variants()) {
    SCOPED_TRACE(v.name);
    const Frame frame = render(v.settings, /*showAo=*/true);
    ASSERT_FALSE(frame.timings.passes.empty());
    double tagged = 0.0;
    std::vector<graph::PassKind> kinds;
    for (const gpu::PassTiming& pass : frame.timings.passes) {
      const graph::PassKind kind = graph::passKindOf(pass);
      // Every pass the node ran is tagged, and as part of the chain.
      EXPECT_TRUE(graph::isAoChainKind(kind))
          << "pass '" << pass.name << "' has kind " << graph::passKindName(kind);
      tagged += pass.milliseconds;
      kinds.push_back(kind);
    }
    ASSERT_TRUE(aoChainMs(frame.timings));
    EXPECT_DOUBLE_EQ(*aoChainMs(frame.timings), tagged);
    EXPECT_DOUBLE_EQ(*aoChainMs(frame.timings), frame.timings.totalMs());
    for (graph::PassKind kind : {graph::PassKind::aoInput, graph::PassKind::aoEstimator,
                                 graph::PassKind::aoBlur, graph::PassKind::aoTemporal})
      EXPECT_NE(std::find(kinds.begin(), kinds.end(), kind), kinds.end())
          << graph::passKindName(kind);
    EXPECT_TRUE(aoEstimatorMs(frame.timings));
    EXPECT_TRUE(aoBlurMs(frame.timings));
  }
}

}  // namespace
}  // namespace fovea::passes
