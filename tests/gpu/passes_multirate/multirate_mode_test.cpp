// The multi-rate AO as one of GD-SSAO's modes (issue 16, item 3): the node
// addGdSsaoPass computes on the gaze's rate tiles in mode multirate and on
// one rate's tiles at a rate above 1, exactly as when given those tiles
// (GdSsaoInputs::rateTiles), falls back as gaze mode does, and refuses what
// has no meaning. What the tiles compute is multirate_ao_test.cpp's.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "engine/graph/executor.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};

// Pixels of 1/60° seen from 808 cm: the periphery's s·fc(E) falls below
// f_d/2, so the gaze's classification has full- and half-rate tiles.
foveation::DisplayGeometry wideDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 808.0, kSize, kSize);
}

GdSsaoSettings hemisphere(AoMode mode) {
  GdSsaoSettings s;
  s.estimator = AoEstimator::hemisphere;
  s.mode = mode;
  return s;
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

class MultiRateMode : public ::testing::Test {
 protected:
  // The node's AO with `settings` and, in the same graph, with `direct`
  // given `directTiles`; gazePx NaN: a lost gaze.
  struct Frame {
    GdSsaoOutputs node;
    std::vector<float> nodeAo, directAo;
  };
  Frame render(const GdSsaoSettings& settings, const GdSsaoSettings& direct,
               const std::optional<foveation::AoRateTiles>& directTiles, glm::dvec2 gazePx,
               const test::SyntheticGBuffer* other = nullptr) {
    Frame frame;
    const test::SyntheticGBuffer& gb = other ? *other : g;
    auto gbuffer = test::uploadGBuffer(gb);
    if (!gbuffer) return frame;
    graph::RenderGraph graph(gb.size);
    const GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                              .normals = graph.importTexture("normals", gbuffer->normals),
                              .projection = gb.projection,
                              .gaze = {.positionPx = gazePx, .valid = std::isfinite(gazePx.x)},
                              .display = wideDisplay()};
    auto node = addGdSsaoPass(graph, shaders, inputs, settings);
    GdSsaoInputs given = inputs;
    if (directTiles) given.rateTiles = &*directTiles;
    auto multiRate = addGdSsaoPass(graph, shaders, given, direct);
    EXPECT_TRUE(node && multiRate) << (node ? multiRate.error().message : node.error().message);
    if (!node || !multiRate) return frame;
    graph.markOutput(node->ao);
    graph.markOutput(multiRate->ao);
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    frame.node = *node;
    frame.nodeAo = graph.outputTexture(node->ao).readFloats();
    frame.directAo = graph.outputTexture(multiRate->ao).readFloats();
    return frame;
  }

  test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

TEST_F(MultiRateMode, MultirateModeIsTheMultiRateNodeOnTheGazesTiles) {
  const Frame frame = render(
      hemisphere(AoMode::multirate), hemisphere(AoMode::gaze),
      foveation::classifyAoRateTiles(wideDisplay(), glm::dvec2(40.0, 30.0), 1.0), {40.0, 30.0});
  ASSERT_EQ(frame.nodeAo.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  EXPECT_EQ(frame.node.effectiveMode, AoMode::multirate);
  EXPECT_TRUE(frame.node.rateTiles.valid());
  EXPECT_FALSE(frame.node.aoRaw.valid());  // the raw AO exists only on the rate grids
  EXPECT_TRUE(frame.node.samples.valid());
  EXPECT_EQ(frame.node.rateTileSizePx, 16);
  const foveation::AoRateTiles& tiles = frame.node.rateTileClasses;
  EXPECT_GT(tiles.countTiles(1), 0);
  EXPECT_GT(tiles.countTiles(2), 0);
  EXPECT_TRUE(sameBits(frame.nodeAo, frame.directAo));
}

TEST_F(MultiRateMode, FullModeAtHalfRateIsEveryTileHalfRateWithNmaxSamples) {
  GdSsaoSettings half = hemisphere(AoMode::full);
  half.rate = 2;
  const Frame frame =
      render(half, hemisphere(AoMode::full),
             foveation::uniformAoRateTiles(kSize, foveation::kAoRateHalf), {40.0, 30.0});
  ASSERT_EQ(frame.nodeAo.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  EXPECT_EQ(frame.node.effectiveMode, AoMode::full);
  EXPECT_EQ(frame.node.rateTileClasses.countTiles(2),
            frame.node.rateTileClasses.tileCount.x * frame.node.rateTileClasses.tileCount.y);
  EXPECT_FALSE(frame.node.samples.valid());  // full mode has no gaze budget
  EXPECT_TRUE(sameBits(frame.nodeAo, frame.directAo));
}

TEST_F(MultiRateMode, ALostGazeMakesMultirateFullModeAtTheRenderResolution) {
  // The reference: full mode on every tile at full rate, given directly,
  // which equals the render resolution's chain (multirate_ao_test.cpp).
  const Frame frame = render(hemisphere(AoMode::multirate), hemisphere(AoMode::full),
                             foveation::uniformAoRateTiles(kSize, 1), {std::nan(""), std::nan("")});
  ASSERT_EQ(frame.nodeAo.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  EXPECT_EQ(frame.node.effectiveMode, AoMode::full);
  EXPECT_TRUE(frame.node.aoRaw.valid());
  EXPECT_FALSE(frame.node.rateTiles.valid());
  EXPECT_TRUE(sameBits(frame.nodeAo, frame.directAo));
}

bool allInUnitRange(const std::vector<float>& ao) {
  return std::all_of(ao.begin(), ao.end(), [](float v) { return v >= 0.0f && v <= 1.0f; });
}

TEST_F(MultiRateMode, AGazeFarOffTheScreenMakesThePeripheryCoarse) {
  // Pulled in to the screen's edge region (renderableGazePx): the far side
  // of the picture is at large eccentricity, quarter rate.
  const Frame frame = render(hemisphere(AoMode::multirate), hemisphere(AoMode::multirate),
                             std::nullopt, {-5000.0, -5000.0});
  ASSERT_EQ(frame.nodeAo.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  EXPECT_EQ(frame.node.effectiveMode, AoMode::multirate);
  EXPECT_GT(frame.node.rateTileClasses.countTiles(4), 0);
  EXPECT_TRUE(allInUnitRange(frame.nodeAo));
  EXPECT_TRUE(sameBits(frame.nodeAo, frame.directAo));
}

TEST_F(MultiRateMode, TargetsOfOnePixelAndOfLessThanATileWork) {
  for (const glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(17, 5)}) {
    const auto small = test::rayCast(test::boxCornerScene(), size);
    const Frame frame = render(hemisphere(AoMode::multirate), hemisphere(AoMode::multirate),
                               std::nullopt, {0.0, 0.0}, &small);
    ASSERT_EQ(frame.nodeAo.size(), static_cast<std::size_t>(size.x * size.y)) << size.x;
    EXPECT_EQ(frame.node.rateTileClasses.tileCount, (size + 15) / 16);
    EXPECT_TRUE(allInUnitRange(frame.nodeAo)) << size.x;
    EXPECT_TRUE(sameBits(frame.nodeAo, frame.directAo)) << size.x;
  }
}

TEST_F(MultiRateMode, WhatHasNoMeaningIsRefused) {
  auto depth = gpu::Texture2D::create("depth", {kSize.x, kSize.y, gpu::TextureFormat::depth32f});
  auto normals = gpu::Texture2D::create("normals", {kSize.x, kSize.y, gpu::TextureFormat::rg16f});
  ASSERT_TRUE(depth && normals);
  graph::RenderGraph graph(kSize);
  const GdSsaoInputs inputs{.depth = graph.importTexture("depth", *depth),
                            .normals = graph.importTexture("normals", *normals),
                            .projection = g.projection,
                            .gaze = {.positionPx = {40.0, 30.0}, .valid = true},
                            .display = wideDisplay()};
  const auto refusal = [&](const GdSsaoSettings& settings) {
    auto added = addGdSsaoPass(graph, shaders, inputs, settings);
    return added ? std::string("accepted") : added.error().message;
  };
  GdSsaoSettings s = hemisphere(AoMode::full);
  s.rate = 3;
  EXPECT_EQ(refusal(s), "AO rate 3; expected 1, 2 or 4");
  s.temporal.enabled = true;
  s.rate = 1;
  EXPECT_NE(refusal(s).find("needs the view's AoHistory"), std::string::npos);
  s = hemisphere(AoMode::multirate);
  s.rateTileSizePx = 24;
  EXPECT_NE(refusal(s).find("tile size 24 px; expected a multiple of 16"), std::string::npos);
}

// A pass's time as the timer records it: name, ms and kind tag.
gpu::PassTiming timed(const char* name, double ms, graph::PassKind kind = graph::PassKind::other) {
  return {name, ms, graph::passKindTag(kind)};
}

TEST(AoChainTime, SumsThePassesOfEitherPathAndOnlyThem) {
  using graph::PassKind;
  const gpu::FrameTimings atRenderSize{.passes = {timed("gbuffer", 5.0, PassKind::gbuffer),
                                                  timed("ao input", 1.0, PassKind::aoInput),
                                                  timed("ssao", 4.0, PassKind::aoEstimator),
                                                  timed("ao blur", 2.0, PassKind::aoBlur)}};
  EXPECT_EQ(aoChainMs(atRenderSize), 7.0);
  EXPECT_EQ(aoEstimatorMs(atRenderSize), 4.0);
  const gpu::FrameTimings onRateGrids{.passes = {timed("gbuffer", 5.0, PassKind::gbuffer),
                                                 timed("ao rate tiles", 0.5, PassKind::aoRateTiles),
                                                 timed("ao input", 1.0, PassKind::aoInput),
                                                 timed("ssao rate 1", 2.0, PassKind::aoEstimator),
                                                 timed("ssao rate 2", 1.0, PassKind::aoEstimator),
                                                 timed("ao blur rate 1", 0.25, PassKind::aoBlur),
                                                 timed("ao blur rate 2", 0.25, PassKind::aoBlur),
                                                 timed("ao upsample", 1.0, PassKind::aoUpsample),
                                                 timed("lighting", 3.0, PassKind::lighting)}};
  EXPECT_EQ(aoChainMs(onRateGrids), 6.0);
  EXPECT_EQ(aoEstimatorMs(onRateGrids), 3.0);
  EXPECT_EQ(aoBlurMs(atRenderSize), 2.0);
  EXPECT_EQ(aoBlurMs(onRateGrids), 0.5);
  EXPECT_EQ(aoChainMs(gpu::FrameTimings{.passes = {timed("gbuffer", 5.0, PassKind::gbuffer)}}),
            std::nullopt);
  // Temporal accumulation with a frame sample divisor: the reprojection
  // before the estimator and the blend after it are the chain's too.
  const gpu::FrameTimings temporal{.passes = {timed("ao input", 1.0, PassKind::aoInput),
                                              timed("ao reproject", 0.5, PassKind::aoReproject),
                                              timed("ssao", 2.0, PassKind::aoEstimator),
                                              timed("ao blur", 1.0, PassKind::aoBlur),
                                              timed("ao temporal", 0.25, PassKind::aoTemporal),
                                              timed("composite", 3.0, PassKind::composite)}};
  EXPECT_EQ(aoChainMs(temporal), 4.75);
}

TEST(AoChainTime, GoesByTheKindTagsNotTheNames) {
  using graph::PassKind;
  // Renamed passes still count; an untagged pass named like an AO pass does not.
  const gpu::FrameTimings renamed{.passes = {timed("depth-normal decode", 1.0, PassKind::aoInput),
                                             timed("hemisphere ao", 4.0, PassKind::aoEstimator),
                                             timed("joint bilateral", 2.0, PassKind::aoBlur),
                                             timed("ssao", 8.0)}};
  EXPECT_EQ(aoChainMs(renamed), 7.0);
  EXPECT_EQ(aoEstimatorMs(renamed), 4.0);
  EXPECT_EQ(aoBlurMs(renamed), 2.0);
}

}  // namespace
}  // namespace fovea::passes
