// Multi-rate foveated AO (issue 16, item 1) on synthetic G-buffers: equal to
// GD-SSAO bit for bit where every tile is full rate (and in every full-rate
// tile among other rates), each rate's samples equal to the CPU reference
// SSAO at the pixels they stand for, no seams on a plane across rate
// boundaries, and no bleeding across depth edges in the upsampling.
#include "engine/passes/multirate_ao.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include <gtest/gtest.h>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ao_upsample.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};  // 15 x 9 tiles, the last row 7 px high

// GD-SSAO's test display (gd_ssao_test.cpp): 1/60° pixels, f_d = 30 cpd, N
// 20..32 over the picture; every pixel's s·fc(E) is above f_d/2, so the
// classification makes every tile full rate.
foveation::DisplayGeometry testDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 344.0, kSize, kSize);
}

GdSsaoSettings hemisphere() {
  GdSsaoSettings s;
  s.estimator = AoEstimator::hemisphere;
  s.mode = AoMode::gaze;
  return s;
}

// Multi-rate AO with the paper's estimator, the tiles given
// (GdSsaoInputs::rateTiles) or the gaze's.
struct MultiRate {
  GdSsaoSettings ao;
  std::optional<foveation::AoRateTiles> tiles;
};
MultiRate multiRate(std::optional<foveation::AoRateTiles> tiles = std::nullopt) {
  GdSsaoSettings ao = hemisphere();
  ao.mode = AoMode::multirate;
  return {.ao = ao, .tiles = std::move(tiles)};
}

// Tiles whose rate changes every few tile columns and rows: 1, 2, 4 in
// diagonal bands, so each rate borders each other rate horizontally,
// vertically and at corners.
foveation::AoRateTiles bandedTiles(glm::ivec2 size) {
  foveation::AoRateTiles tiles = foveation::uniformAoRateTiles(size, 1);
  for (int ty = 0; ty < tiles.tileCount.y; ++ty)
    for (int tx = 0; tx < tiles.tileCount.x; ++tx) {
      const int band = ((tx + ty) / 2) % 3;
      tiles.rates[static_cast<std::size_t>(ty) * tiles.tileCount.x + tx] =
          static_cast<std::uint8_t>(1 << band);
    }
  return tiles;
}

struct Frame {
  std::vector<float> gaze, multiRate;  // blurred AO at the render size, GL rows
  std::array<std::vector<float>, 3> raw;
  GdSsaoOutputs outputs;  // the multi-rate node's
};

// The render pixel (GL rows) sample (i, j) of `rate` stands for, as
// ao_rate_tiles.glsl places it: columns from the left, rows from the top.
glm::ivec2 samplePixel(glm::ivec2 sample, int rate) {
  const int rows = (kSize.y + rate - 1) / rate;
  const glm::ivec2 offset(rate / 2, kSize.y - 1 - rate * (rows - 1) - rate / 2);
  return glm::clamp(sample * rate + offset, glm::ivec2(0), kSize - 1);
}

// The rate of GL pixel (x, y) under `tiles` (rows top first).
int rateAtGlPixel(const foveation::AoRateTiles& tiles, int x, int y) {
  return tiles.rateAtPixel(x, tiles.targetPx.y - 1 - y);
}

class MultiRateAo : public ::testing::Test {
 protected:
  // GD-SSAO (gaze mode) and multi-rate AO in one graph on `g`.
  Frame render(const test::SyntheticGBuffer& g, glm::dvec2 gazePx, const MultiRate& settings,
               const foveation::DisplayGeometry& display = testDisplay()) {
    Frame frame;
    auto gbuffer = test::uploadGBuffer(g);
    if (!gbuffer) return frame;
    graph::RenderGraph graph(g.size);
    const GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                              .normals = graph.importTexture("normals", gbuffer->normals),
                              .projection = g.projection,
                              .gaze = {.positionPx = gazePx},
                              .display = display};
    GdSsaoSettings gazeMode = settings.ao;
    gazeMode.mode = AoMode::gaze;
    auto gaze = addGdSsaoPass(graph, shaders, inputs, gazeMode);
    GdSsaoInputs tiled = inputs;
    if (settings.tiles) tiled.rateTiles = &*settings.tiles;
    auto multiRate = addGdSsaoPass(graph, shaders, tiled, settings.ao);
    EXPECT_TRUE(gaze && multiRate) << (gaze ? multiRate.error().message : gaze.error().message);
    if (!gaze || !multiRate) return frame;
    graph.markOutput(gaze->ao);
    graph.markOutput(multiRate->ao);
    for (const graph::Texture& raw : multiRate->rawPerRate)
      if (raw.valid()) graph.markOutput(raw);
    auto compiled = graph.compile(executor.limits());
    EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
    auto executed = graph.execute(executor);
    EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
    frame.gaze = graph.outputTexture(gaze->ao).readFloats();
    frame.multiRate = graph.outputTexture(multiRate->ao).readFloats();
    for (std::size_t i = 0; i < 3; ++i)
      if (multiRate->rawPerRate[i].valid())
        frame.raw[i] = graph.outputTexture(multiRate->rawPerRate[i]).readFloats();
    frame.outputs = *multiRate;
    return frame;
  }

  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

TEST_F(MultiRateAo, WhereEveryTileIsFullRateItIsGazeModeBitForBit) {
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  // Classified from the gaze (every tile full on this display), then the
  // same with the tiles given.
  MultiRate settings = multiRate();
  for (int given = 0; given < 2; ++given) {
    if (given) settings.tiles = foveation::uniformAoRateTiles(kSize, 1);
    const Frame frame = render(g, {150.0, 70.0}, settings);
    ASSERT_EQ(frame.multiRate.size(), static_cast<std::size_t>(kSize.x * kSize.y));
    EXPECT_EQ(frame.outputs.rateTileClasses.countTiles(1), 15 * 9);
    EXPECT_EQ(
        std::memcmp(frame.gaze.data(), frame.multiRate.data(), frame.gaze.size() * sizeof(float)),
        0);
    // The AO is not trivially 1: the corner's creases occlude.
    EXPECT_LT(*std::min_element(frame.multiRate.begin(), frame.multiRate.end()), 0.7f);
  }
}

TEST_F(MultiRateAo, FullRateTilesAmongOtherRatesAreGazeModeBitForBit) {
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  const foveation::AoRateTiles tiles = bandedTiles(kSize);
  ASSERT_GT(tiles.countTiles(1), 0);
  ASSERT_GT(tiles.countTiles(2), 0);
  ASSERT_GT(tiles.countTiles(4), 0);
  const Frame frame = render(g, {40.0, 100.0}, multiRate(tiles));
  ASSERT_EQ(frame.multiRate.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  int full = 0, differingElsewhere = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kSize.x + x;
      if (rateAtGlPixel(tiles, x, y) == 1) {
        ++full;
        ASSERT_EQ(std::memcmp(&frame.gaze[i], &frame.multiRate[i], sizeof(float)), 0)
            << "GL pixel (" << x << ", " << y << "): gaze " << frame.gaze[i] << ", multi-rate "
            << frame.multiRate[i];
      } else {
        differingElsewhere += frame.gaze[i] != frame.multiRate[i];
      }
    }
  std::printf("full-rate tiles: %d px identical to gaze mode; %d px of other rates differ\n", full,
              differingElsewhere);
  EXPECT_GT(differingElsewhere, 0) << "coarser rates must change some pixels";
}

// The CPU reference SSAO of every pixel with noise rotation `rotation` and
// the GPU budget's per-pixel counts (GL rows).
std::vector<double> cpuSsaoWithRotation(const test::SyntheticGBuffer& g, glm::vec2 rotation,
                                        const std::vector<int>& counts) {
  ao::SsaoNoise noise;
  noise.fill(rotation);
  const SsaoSettings s;
  const reference::SsaoReferenceSettings ref{s.radiusM, s.biasM, s.biasDepthFactor, 32, counts};
  auto cpu = reference::ssaoReference(test::view(g), g.projection, *ao::ssaoKernel(32), noise, ref);
  EXPECT_TRUE(cpu) << cpu.error().message;
  return cpu ? *cpu : std::vector<double>(g.depth.size(), -1.0);
}

TEST_F(MultiRateAo, EachRatesSamplesAreTheCpuReferenceAtTheirPixels) {
  // A sample of rate r at (i, j) is SSAO at the pixel it stands for
  // (samplePixel) with that pixel's N(E) and the rotation of the sample's own
  // place in the 4 × 4 noise tile.
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  const foveation::AoRateTiles tiles = bandedTiles(kSize);
  const Frame frame = render(g, {40.0, 100.0}, multiRate(tiles));
  std::vector<int> counts(static_cast<std::size_t>(kSize.x * kSize.y));
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x)
      counts[static_cast<std::size_t>(y) * kSize.x + x] =
          foveation::sampleCountAt(frame.outputs.budget, x, kSize.y - 1 - y);
  std::array<std::vector<double>, 16> cpu;
  const ao::SsaoNoise noise = ao::ssaoRotationNoise();
  for (std::size_t k = 0; k < 16; ++k) cpu[k] = cpuSsaoWithRotation(g, noise[k], counts);
  const std::vector<std::uint32_t> codes = foveation::aoRateTileCodes(tiles);
  for (std::size_t level = 0; level < 3; ++level) {
    const int rate = 1 << level;
    const glm::ivec2 grid = aoRateGridSize(kSize, rate);
    ASSERT_EQ(frame.raw[level].size(), static_cast<std::size_t>(grid.x * grid.y)) << rate;
    double maxDiff = 0.0, sumDiff = 0.0;
    int compared = 0, skipped = 0;
    for (int j = 0; j < grid.y; ++j)
      for (int i = 0; i < grid.x; ++i) {
        const glm::ivec2 p = samplePixel({i, j}, rate);
        const int tileX = p.x / 16, tileY = (kSize.y - 1 - p.y) / 16;
        const std::uint32_t code = codes[static_cast<std::size_t>(tileY) * 15 + tileX];
        const float gpu = frame.raw[level][static_cast<std::size_t>(j) * grid.x + i];
        if (!(code & (4u << level))) {
          ++skipped;  // not drawn: the texture holds whatever it held
          continue;
        }
        const double want = cpu[static_cast<std::size_t>((j & 3) * 4 + (i & 3))]
                               [static_cast<std::size_t>(p.y) * kSize.x + p.x];
        const double diff = std::abs(double(gpu) - want);
        maxDiff = std::max(maxDiff, diff);
        sumDiff += diff;
        ++compared;
      }
    std::printf("rate %d: %d samples vs CPU reference, max |diff| %.5f, mean %.2e; %d skipped\n",
                rate, compared, maxDiff, sumDiff / std::max(compared, 1), skipped);
    EXPECT_GT(compared, 100);
    EXPECT_GT(skipped, 100);
    // As gd_ssao_test.cpp bounds GD-SSAO against the same reference.
    EXPECT_LE(maxDiff, 1e-3) << "rate " << rate;
    EXPECT_LE(sumDiff / compared, 1e-4) << "rate " << rate;
  }
}

TEST_F(MultiRateAo, APlaneAcrossRateBoundariesHasNoSeams) {
  // A floor filling the picture, seen from 3 m at 56° down: its depth
  // changes across every tile. The tiles of the gaze on a display where the
  // picture spans 1.7° (1/141° pixels: f_d = 70 cpd, full rate within 0.7°
  // of the gaze, half until 4.5°) and the banded tiles. Nothing occludes a
  // plane, so its AO is 1 throughout and any seam, stale texel or sample
  // left uncomputed would show; the next test has AO that varies.
  test::SyntheticScene scene;
  scene.eye = {0.0, 3.0, 0.0};
  scene.target = {0.0, 0.0, -2.0};
  scene.planes = {test::floorPlane};
  const auto g = test::rayCast(scene, kSize);
  const auto display = *foveation::DisplayGeometry::make(24.0, 13.5, 808.0, kSize, kSize);
  const std::vector<double> reference = test::cpuSsao(g, SsaoSettings{});
  for (int banded = 0; banded < 2; ++banded) {
    MultiRate settings = multiRate();
    if (banded) settings.tiles = bandedTiles(kSize);
    const Frame frame = render(g, {30.0, 20.0}, settings, display);
    ASSERT_EQ(frame.multiRate.size(), static_cast<std::size_t>(kSize.x * kSize.y));
    const foveation::AoRateTiles& tiles = frame.outputs.rateTileClasses;
    EXPECT_GT(tiles.countTiles(1), 0);
    EXPECT_GT(tiles.countTiles(2), 0);
    double largestStep = 0.0, largestFromReference = 0.0;
    int boundaryPairs = 0;
    for (int y = 0; y < kSize.y; ++y)
      for (int x = 0; x < kSize.x; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * kSize.x + x;
        ASSERT_GT(g.depth[i], 0.0f) << "the floor fills the picture";
        largestFromReference =
            std::max(largestFromReference, std::abs(double(frame.multiRate[i]) - reference[i]));
        for (const glm::ivec2 next : {glm::ivec2(x + 1, y), glm::ivec2(x, y + 1)}) {
          if (next.x >= kSize.x || next.y >= kSize.y) continue;
          const std::size_t k = static_cast<std::size_t>(next.y) * kSize.x + next.x;
          largestStep =
              std::max(largestStep, std::abs(double(frame.multiRate[i]) - frame.multiRate[k]));
          boundaryPairs +=
              rateAtGlPixel(tiles, x, y) != rateAtGlPixel(tiles, next.x, next.y) ? 1 : 0;
        }
      }
    std::printf(
        "%s tiles (%d full, %d half, %d quarter): %d pixel pairs across rates; largest "
        "step %.5f, largest difference from the CPU reference %.5f\n",
        banded ? "banded" : "gaze", tiles.countTiles(1), tiles.countTiles(2), tiles.countTiles(4),
        boundaryPairs, largestStep, largestFromReference);
    EXPECT_GT(boundaryPairs, 100);
    EXPECT_LE(largestStep, 1.0 / 255.0);
    EXPECT_LE(largestFromReference, 1.0 / 255.0);
  }
}

TEST_F(MultiRateAo, OccludedFloorAcrossRateBoundariesStepsLittleMoreThanGazeMode) {
  // The box corner's floor, darkening towards the walls: across every rate
  // boundary, how much larger the step between two floor pixels is than gaze
  // mode's step there (the AO's own change between the two pixels). With
  // the gaze's tiles (1/141° pixels as in the plane test: full and half
  // rate) at most 1/255 (measured 0.25/255). With the banded tiles, where
  // quarter rate meets full rate close to the creases (the model never puts
  // them side by side), at most 3/255: measured 2.5-2.7/255 for gazes all
  // over the frame. The blend over half a tile spreads the rates' difference
  // in AO there (up to 0.08) at 1/8 of it per pixel.
  const auto g = test::rayCast(test::boxCornerScene(), kSize);
  const auto display = *foveation::DisplayGeometry::make(24.0, 13.5, 808.0, kSize, kSize);
  auto floorAt = [&](glm::ivec2 p) {
    // Floor pixels whose 5 x 5 neighbourhood is floor: off the creases.
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx) {
        const glm::ivec2 q = glm::clamp(p + glm::ivec2(dx, dy), glm::ivec2(0), kSize - 1);
        const std::size_t k = static_cast<std::size_t>(q.y) * kSize.x + q.x;
        if (!(g.depth[k] > 0.0f) || std::abs(g.normals[k].y) < 0.5f) return false;
      }
    return true;
  };
  for (int banded = 0; banded < 2; ++banded) {
    const Frame frame =
        render(g, {180.0, 30.0}, banded ? multiRate(bandedTiles(kSize)) : multiRate(), display);
    ASSERT_EQ(frame.multiRate.size(), static_cast<std::size_t>(kSize.x * kSize.y));
    const foveation::AoRateTiles& tiles = frame.outputs.rateTileClasses;
    double largest = 0.0, darkest = 1.0;
    int pairs = 0;
    for (int y = 0; y < kSize.y; ++y)
      for (int x = 0; x < kSize.x; ++x)
        for (const glm::ivec2 next : {glm::ivec2(x + 1, y), glm::ivec2(x, y + 1)}) {
          if (next.x >= kSize.x || next.y >= kSize.y) continue;
          if (rateAtGlPixel(tiles, x, y) == rateAtGlPixel(tiles, next.x, next.y)) continue;
          if (!floorAt({x, y}) || !floorAt(next)) continue;
          const std::size_t i = static_cast<std::size_t>(y) * kSize.x + x;
          const std::size_t k = static_cast<std::size_t>(next.y) * kSize.x + next.x;
          const double step = double(frame.multiRate[k]) - frame.multiRate[i];
          const double gazeStep = double(frame.gaze[k]) - frame.gaze[i];
          largest = std::max(largest, std::abs(step) - std::abs(gazeStep));
          darkest = std::min(darkest, double(frame.multiRate[i]));
          ++pairs;
        }
    std::printf(
        "%s tiles (%d full, %d half, %d quarter): %d floor pixel pairs across rates "
        "(darkest %.3f); largest step beyond gaze mode's %.5f (%.2f/255)\n",
        banded ? "banded" : "gaze", tiles.countTiles(1), tiles.countTiles(2), tiles.countTiles(4),
        pairs, darkest, largest, 255.0 * largest);
    EXPECT_GT(pairs, 100);
    EXPECT_LT(darkest, 0.98);
    EXPECT_LE(largest, (banded ? 3.0 : 1.0) / 255.0);
  }
}

TEST_F(MultiRateAo, UpsamplingDoesNotBleedAcrossDepthEdges) {
  // A box face in front of a wall, both facing the camera: a pure depth
  // edge. Each rate's AO is 0.25 on samples standing for box pixels, 0.75 on
  // wall ones; every upsampled pixel must take its own surface's value
  // exactly, whatever the rate of its tile (the banded tiles cross the edge
  // everywhere).
  test::SyntheticScene scene = test::facingWallScene(4.0);
  scene.boxes = {{{-0.8, -0.5, 0.0}, {0.8, 0.5, 1.5}}};  // front face 1.5 m before the wall
  const auto g = test::rayCast(scene, kSize);
  const foveation::AoRateTiles tiles = bandedTiles(kSize);
  auto onBox = [&](glm::ivec2 p) {
    const float depth = g.depth[static_cast<std::size_t>(p.y) * kSize.x + p.x];
    return depth > 0.0f && depth > 1.05f * g.depth[0];  // nearer than the wall (reversed Z)
  };
  auto gbuffer = test::uploadGBuffer(g);
  ASSERT_TRUE(gbuffer);
  std::array<std::optional<gpu::Texture2D>, 3> lowAo;
  for (std::size_t level = 0; level < 3; ++level) {
    const int rate = 1 << level;
    const glm::ivec2 grid = aoRateGridSize(kSize, rate);
    std::vector<float> values(static_cast<std::size_t>(grid.x * grid.y));
    for (int j = 0; j < grid.y; ++j)
      for (int i = 0; i < grid.x; ++i)
        values[static_cast<std::size_t>(j) * grid.x + i] =
            onBox(samplePixel({i, j}, rate)) ? 0.25f : 0.75f;
    auto texture = gpu::Texture2D::create("low ao", {grid.x, grid.y, gpu::TextureFormat::r16f});
    ASSERT_TRUE(texture);
    texture->upload(std::as_bytes(std::span(values)));
    lowAo[level] = std::move(*texture);
  }
  graph::RenderGraph graph(kSize);
  auto aoInput = addAoInputPass(graph, shaders,
                                {.depth = graph.importTexture("depth", gbuffer->depth),
                                 .normals = graph.importTexture("normals", gbuffer->normals),
                                 .projection = g.projection});
  ASSERT_TRUE(aoInput);
  auto ao = addAoUpsamplePass(graph, shaders,
                              {.aoInput = *aoInput,
                               .tiles = addAoRateTilesPass(graph, tiles),
                               .fullRate = graph.importTexture("full", *lowAo[0]),
                               .halfRate = graph.importTexture("half", *lowAo[1]),
                               .quarterRate = graph.importTexture("quarter", *lowAo[2]),
                               .projection = g.projection});
  ASSERT_TRUE(ao) << ao.error().message;
  graph.markOutput(*ao);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  const std::vector<float> out = graph.outputTexture(*ao).readFloats();
  int box = 0, wall = 0, wrong = 0, edgePixelsInCoarseTiles = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const bool near = onBox({x, y});
      (near ? box : wall) += 1;
      const float want = near ? 0.25f : 0.75f;
      const float got = out[static_cast<std::size_t>(y) * kSize.x + x];
      if (got != want && ++wrong <= 5)
        ADD_FAILURE() << "GL pixel (" << x << ", " << y << ") on the " << (near ? "box" : "wall")
                      << " (rate " << rateAtGlPixel(tiles, x, y) << "): " << got;
      const bool edge = x + 1 < kSize.x && near != onBox({x + 1, y});
      edgePixelsInCoarseTiles += edge && rateAtGlPixel(tiles, x, y) > 1;
    }
  std::printf(
      "%d box and %d wall pixels, %d edge pixels in half- or quarter-rate tiles: %d wrong\n", box,
      wall, edgePixelsInCoarseTiles, wrong);
  EXPECT_GT(box, 3000);
  EXPECT_GT(edgePixelsInCoarseTiles, 20);
  EXPECT_EQ(wrong, 0);
}

TEST_F(MultiRateAo, SettingsAndTilesAreChecked) {
  const auto g = test::rayCast(test::boxCornerScene(), {64, 64});
  auto depth = gpu::Texture2D::create("depth", {64, 64, gpu::TextureFormat::depth32f});
  auto normals = gpu::Texture2D::create("normals", {64, 64, gpu::TextureFormat::rg16f});
  ASSERT_TRUE(depth && normals);
  graph::RenderGraph graph({64, 64});
  const GdSsaoInputs inputs{.depth = graph.importTexture("depth", *depth),
                            .normals = graph.importTexture("normals", *normals),
                            .projection = g.projection,
                            .gaze = {.positionPx = {32.0, 32.0}},
                            .display = testDisplay()};
  const MultiRate settings = multiRate();
  const foveation::AoRateTiles wrongSize = foveation::uniformAoRateTiles({65, 64}, 2);
  GdSsaoInputs wrongTiles = inputs;
  wrongTiles.rateTiles = &wrongSize;
  auto refused = addGdSsaoPass(graph, shaders, wrongTiles, settings.ao);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("65x64"), std::string::npos) << refused.error().message;
  foveation::AoRateTiles badRate = foveation::uniformAoRateTiles({64, 64}, 2);
  badRate.rates[5] = 3;
  GdSsaoInputs badRateTiles = inputs;
  badRateTiles.rateTiles = &badRate;
  refused = addGdSsaoPass(graph, shaders, badRateTiles, settings.ao);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("rate 3"), std::string::npos) << refused.error().message;
  GdSsaoSettings both = settings.ao;
  both.rate = 2;
  const foveation::AoRateTiles fine = foveation::uniformAoRateTiles({64, 64}, 1);
  GdSsaoInputs given = inputs;
  given.rateTiles = &fine;
  refused = addGdSsaoPass(graph, shaders, given, both);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("one or the other"), std::string::npos)
      << refused.error().message;
  GdSsaoSettings off = settings.ao;
  off.mode = AoMode::off;
  auto none = addGdSsaoPass(graph, shaders, inputs, off);
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->ao.valid());
  // A lost gaze: full mode at the render resolution (which the rate-1 tiles
  // equal bit for bit), no rate tiles.
  GdSsaoInputs lost = inputs;
  lost.gaze.positionPx = glm::dvec2(std::nan(""), 0.0);
  auto fallback = addGdSsaoPass(graph, shaders, lost, settings.ao);
  ASSERT_TRUE(fallback);
  EXPECT_EQ(fallback->effectiveMode, AoMode::full);
  EXPECT_FALSE(fallback->rateTiles.valid());
}

TEST_F(MultiRateAo, RateViewColoursEachTileByItsRate) {
  const foveation::AoRateTiles tiles = bandedTiles(kSize);
  graph::RenderGraph graph(kSize);
  auto view = addAoRateTileViewPass(graph, shaders, addAoRateTilesPass(graph, tiles).codes, 16);
  ASSERT_TRUE(view) << view.error().message;
  graph.markOutput(*view);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  const std::vector<std::byte> rgba = graph.outputTexture(*view).readBytes(gpu::RowOrder::topFirst);
  ASSERT_EQ(rgba.size(), static_cast<std::size_t>(kSize.x * kSize.y * 4));
  // Inside each tile (off its border line): red full, yellow half, blue quarter.
  for (int ty = 0; ty < tiles.tileCount.y; ++ty)
    for (int tx = 0; tx < tiles.tileCount.x; ++tx) {
      const int x = tx * 16 + 5, y = std::min(ty * 16 + 5, kSize.y - 1);
      const std::size_t i = (static_cast<std::size_t>(y) * kSize.x + x) * 4;
      const int r = int(rgba[i]), g = int(rgba[i + 1]), b = int(rgba[i + 2]);
      const int rate = tiles.rateOfTile(tx, ty);
      const bool red = r > 150 && g < 100 && b<100, yellow = r> 150 && g > 150 &&
                       b<100, blue = b> 150 && r < 100;
      EXPECT_TRUE(rate == 1   ? red
                  : rate == 2 ? yellow
                              : blue)
          << "tile (" << tx << ", " << ty << ") rate " << rate << ": " << r << " " << g << " " << b;
    }
}

}  // namespace
}  // namespace fovea::passes
