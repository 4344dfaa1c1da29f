// The AO node's mode space as a test (issue 28, item 4): every cell of
// estimator {hemisphere, gtao} × mode {full, gaze, multirate} × rate {1, 2,
// 4} × temporal {off, accumulate, accumulate with a frame divisor of 2} —
// 54 cells — runs through addGdSsaoPass, two frames (the second reads the
// first's history), and gives a finite AO in [0, 1] at the render size that
// something occludes. In the gaze-dependent cells, wherever the plan gives
// Nmax at the cell's finest rate (the white spot, its neighbourhood included),
// the final AO equals full mode's at the same estimator, rate and temporal
// setting bit for bit, and somewhere outside it differs. What each estimator
// computes against its CPU reference is the estimators' own tests' (and
// gtao_rate_grid_test.cpp's for GTAO on rate grids).
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include "engine/graph/executor.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr glm::ivec2 kSize{240, 135};  // 15 x 9 tiles

// 1/60° pixels (24 x 13.5 cm seen from 344 cm, gd_ssao_test.cpp's): with
// the gaze at kGazePx a white spot of some 11,000 px and N falling outside
// it, every tile full rate. From 808 cm (multirate_mode_test.cpp's) the
// white spot shrinks to a few pixels and the periphery's tiles turn half
// rate: where the multirate cells mix rates.
foveation::DisplayGeometry whiteSpotDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 344.0, kSize, kSize);
}
foveation::DisplayGeometry mixedRateDisplay() {
  return *foveation::DisplayGeometry::make(24.0, 13.5, 808.0, kSize, kSize);
}
constexpr glm::dvec2 kGazePx{20.0, 67.0};

enum class Temporal { off, accumulate, divisor2 };

struct Cell {
  AoEstimator estimator;
  AoMode mode;
  int rate;
  Temporal temporal;
};

// ctest names each cell by this (not by its bytes).
void PrintTo(const Cell& cell, std::ostream* os);

std::vector<Cell> allCells() {
  std::vector<Cell> cells;
  for (AoEstimator estimator : {AoEstimator::hemisphere, AoEstimator::gtao})
    for (AoMode mode : {AoMode::full, AoMode::gaze, AoMode::multirate})
      for (int rate : {1, 2, 4})
        for (Temporal temporal : {Temporal::off, Temporal::accumulate, Temporal::divisor2})
          cells.push_back({estimator, mode, rate, temporal});
  return cells;
}

std::string cellName(const ::testing::TestParamInfo<Cell>& info) {
  const Cell& c = info.param;
  const char* temporal = c.temporal == Temporal::off          ? "still"
                         : c.temporal == Temporal::accumulate ? "accumulated"
                                                              : "divisor2";
  return std::string(aoEstimatorName(c.estimator)) + "_" + aoModeName(c.mode) + "_rate" +
         std::to_string(c.rate) + "_" + temporal;
}

void PrintTo(const Cell& cell, std::ostream* os) { *os << cellName({cell, 0}); }

GdSsaoSettings settingsOf(const Cell& c) {
  GdSsaoSettings s;
  s.estimator = c.estimator;
  s.mode = c.mode;
  s.rate = c.rate;
  s.temporal.enabled = c.temporal != Temporal::off;
  s.temporal.frameSampleDivisor = c.temporal == Temporal::divisor2 ? 2 : 1;
  return s;
}

struct CellFrame {
  std::vector<float> ao;  // the final AO of the second frame, GL rows
  GdSsaoOutputs outputs;
};

class AoCell : public ::testing::TestWithParam<Cell> {
 protected:
  // Two frames of the cell with one history; the camera stands still, so the
  // second frame accumulates where the cell accumulates.
  CellFrame render(const GdSsaoSettings& settings,
                   const foveation::DisplayGeometry& display = whiteSpotDisplay()) {
    CellFrame frame;
    AoHistory history;
    for (int f = 0; f < 2; ++f) {
      graph::RenderGraph graph(kSize);
      const GdSsaoInputs inputs{.depth = graph.importTexture("depth", gbuffer->depth),
                                .normals = graph.importTexture("normals", gbuffer->normals),
                                .projection = g.projection,
                                .gaze = {.positionPx = kGazePx, .valid = true},
                                .display = display,
                                .view = glm::mat4(1.0f),
                                .history = &history};
      auto added = addGdSsaoPass(graph, shaders, inputs, settings);
      EXPECT_TRUE(added) << added.error().message;
      if (!added) return frame;
      graph.markOutput(added->ao);
      auto compiled = graph.compile(executor.limits());
      EXPECT_TRUE(compiled) << (compiled ? "" : compiled.error().message);
      auto executed = graph.execute(executor);
      EXPECT_TRUE(executed) << (executed ? "" : executed.error().message);
      if (!compiled || !executed) return frame;
      frame.ao = graph.outputTexture(added->ao).readFloats();
      frame.outputs = *added;
    }
    return frame;
  }

  test::SyntheticGBuffer g = test::rayCast(test::boxCornerScene(), kSize);
  std::optional<test::GBufferTextures> gbuffer = test::uploadGBuffer(g);
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

// Whether every pixel within `margin` of GL pixel (x, y) has N = Nmax and
// every tile within one of its tile has the cell's finest rate: what the
// blur, the upsampling and the rate blending read there is then what full
// mode computes.
bool insideWhiteSpot(const GdSsaoOutputs& out, int x, int y, int margin, int rate) {
  const foveation::SampleBudget& budget = out.budget;
  for (int dy = -margin; dy <= margin; ++dy)
    for (int dx = -margin; dx <= margin; ++dx) {
      const int px = std::clamp(x + dx, 0, kSize.x - 1);
      const int py = std::clamp(y + dy, 0, kSize.y - 1);
      if (foveation::sampleCountAt(budget, px, kSize.y - 1 - py) != budget.maxSamples) return false;
    }
  const foveation::AoRateTiles& tiles = out.rateTileClasses;
  if (tiles.rates.empty()) return rate == 1;
  const int tile = tiles.tileSizePx;
  const int tx = x / tile, ty = (kSize.y - 1 - y) / tile;
  for (int j = ty - 1; j <= ty + 1; ++j)
    for (int i = tx - 1; i <= tx + 1; ++i)
      if (i >= 0 && j >= 0 && i < tiles.tileCount.x && j < tiles.tileCount.y &&
          tiles.rateOfTile(i, j) != rate)
        return false;
  return true;
}

TEST_P(AoCell, RunsAndItsWhiteSpotIsFullModes) {
  const Cell cell = GetParam();
  ASSERT_TRUE(gbuffer);
  const CellFrame frame = render(settingsOf(cell));
  ASSERT_EQ(frame.ao.size(), static_cast<std::size_t>(kSize.x * kSize.y));
  EXPECT_EQ(frame.outputs.effectiveMode, cell.mode);
  int outOfRange = 0;
  float darkest = 1.0f;
  for (float v : frame.ao) {
    outOfRange += !(v >= 0.0f && v <= 1.0f);
    darkest = std::min(darkest, v);
  }
  EXPECT_EQ(outOfRange, 0);
  EXPECT_LT(darkest, 0.9f) << "the box corner's creases occlude";
  EXPECT_EQ(frame.outputs.rateTiles.valid(), cell.rate > 1 || cell.mode == AoMode::multirate);
  EXPECT_EQ(frame.outputs.historyWeight.valid(), cell.temporal != Temporal::off);
  EXPECT_EQ(frame.outputs.historyCount.valid(), cell.temporal == Temporal::divisor2);
  if (!isGazeDependent(cell.mode)) return;

  Cell fullCell = cell;
  fullCell.mode = AoMode::full;
  const CellFrame full = render(settingsOf(fullCell));
  ASSERT_EQ(full.ao.size(), frame.ao.size());
  // The blur's window (2 samples each way) and the upsampling's 2 x 2, in
  // render pixels at the cell's rate, with room to spare.
  const int margin = 6 * cell.rate + 2;
  int whiteSpot = 0, differingOutside = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * kSize.x + x;
      if (insideWhiteSpot(frame.outputs, x, y, margin, cell.rate)) {
        ++whiteSpot;
        ASSERT_EQ(std::memcmp(&frame.ao[i], &full.ao[i], sizeof(float)), 0)
            << "GL pixel (" << x << ", " << y << "): " << frame.ao[i] << ", full mode "
            << full.ao[i];
      } else {
        differingOutside += frame.ao[i] != full.ao[i];
      }
    }
  std::printf("%s: %d white-spot pixels equal to full mode's, %d outside differ\n",
              cellName({cell, 0}).c_str(), whiteSpot, differingOutside);
  EXPECT_GT(whiteSpot, 1000) << "the white spot must be large enough to compare";
  EXPECT_GT(differingOutside, 0) << "the periphery must take fewer samples or coarser rates";
  if (cell.mode != AoMode::multirate) return;

  // Rates mixed (from 808 cm the gaze's tiles are full and half rate): the
  // cell's finest rate round the gaze, none finer, and at rate 1 half-rate
  // tiles outside.
  const CellFrame mixed = render(settingsOf(cell), mixedRateDisplay());
  ASSERT_EQ(mixed.ao.size(), frame.ao.size());
  const foveation::AoRateTiles& tiles = mixed.outputs.rateTileClasses;
  EXPECT_GT(tiles.countTiles(cell.rate), 0);
  if (cell.rate == 1) {
    EXPECT_GT(tiles.countTiles(2), 0);
  }
  for (int finer = 1; finer < cell.rate; finer *= 2) EXPECT_EQ(tiles.countTiles(finer), 0);
  EXPECT_TRUE(std::all_of(mixed.ao.begin(), mixed.ao.end(),
                          [](float v) { return v >= 0.0f && v <= 1.0f; }));
}

INSTANTIATE_TEST_SUITE_P(EveryCell, AoCell, ::testing::ValuesIn(allCells()), cellName);

}  // namespace
}  // namespace fovea::passes
