// The multi-rate AO tiles (issue 16, item 1) against a brute-force
// classification that evaluates every pixel centre of every tile, and
// against rate boundaries worked out by hand from Eq. 2.
#include "engine/foveation/ao_rate_tiles.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "engine/foveation/fovea_gaze.hpp"
#include "engine/foveation/gd_csf.hpp"

namespace fovea::foveation {
namespace {

constexpr double kDegPerRad = 57.29577951308232;

// The eccentricity below which a rate is needed: s·E1·E2/(f_d·fraction) - E2
// (Eq. 2 solved for E), written out here, not through cutoffFrequencyCpd.
double boundaryDeg(double fdCpd, double fraction, double scale) {
  return scale * 43.1 * 3.118 / (fdCpd * fraction) - 3.118;
}

// Every pixel centre of the tile: the rate from its smallest E.
int bruteForceRate(const DisplayGeometry& display, glm::dvec2 gazePx, double scale, int tileX,
                   int tileY, int tileSizePx) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int y = tileY * tileSizePx; y < std::min((tileY + 1) * tileSizePx, display.renderPx.y); ++y)
    for (int x = tileX * tileSizePx; x < std::min((tileX + 1) * tileSizePx, display.renderPx.x);
         ++x)
      smallest = std::min(smallest, display.eccentricityDeg({x + 0.5, y + 0.5}, gazePx));
  const double fd = rateLimitCpd(display);
  if (smallest <= boundaryDeg(fd, 0.5, scale)) return 1;
  if (smallest <= boundaryDeg(fd, 0.25, scale)) return 2;
  return 4;
}

void expectEqualsBruteForce(const DisplayGeometry& display, glm::dvec2 gazePx, double scale) {
  const AoRateTiles tiles = classifyAoRateTiles(display, gazePx, scale);
  ASSERT_EQ(tiles.tileCount, (display.renderPx + 15) / 16);
  int differing = 0;
  for (int ty = 0; ty < tiles.tileCount.y; ++ty)
    for (int tx = 0; tx < tiles.tileCount.x; ++tx)
      if (tiles.rateOfTile(tx, ty) != bruteForceRate(display, gazePx, scale, tx, ty, 16)) {
        if (++differing <= 5)
          ADD_FAILURE() << "tile (" << tx << ", " << ty << ") of " << display.renderPx.x << "x"
                        << display.renderPx.y << ", gaze (" << gazePx.x << ", " << gazePx.y
                        << "): rate " << tiles.rateOfTile(tx, ty);
      }
  EXPECT_EQ(differing, 0);
}

TEST(AoRateTiles, LimitIsTheCentresCoarserAxisOnTheRenderGrid) {
  // 1920 px over 51 cm: 0.0265625 cm per pixel at 65 cm spans
  // 2·atan(0.01328125/65) = 0.0234141° (vertically 28.5/1080 cm: 0.0232628°);
  // f_d = 0.5/0.0234141 = 21.3546 cpd.
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1920, 1080});
  EXPECT_NEAR(rateLimitCpd(display), 21.3546, 1e-3);
  EXPECT_NEAR(rateLimitCpd(display), 0.5 / (2.0 * std::atan(0.5 * 51.0 / 1920 / 65.0) * kDegPerRad),
              1e-9);
  // Never above the model's f_d (the mean of both axes).
  EXPECT_LE(rateLimitCpd(display), displayLimitCpd(display));
}

TEST(AoRateTiles, RateFromTheCutoff) {
  EXPECT_EQ(aoRateForCutoff(10.0, 20.0), 1);  // exactly f_d/2: full
  EXPECT_EQ(aoRateForCutoff(9.999, 20.0), 2);
  EXPECT_EQ(aoRateForCutoff(5.0, 20.0), 2);  // exactly f_d/4: half
  EXPECT_EQ(aoRateForCutoff(4.999, 20.0), 4);
  EXPECT_EQ(aoRateForCutoff(0.0, 20.0), 4);
}

TEST(AoRateTiles, EqualsBruteForceAt1080pForGazesOnAndOffTheScreen) {
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1920, 1080});
  for (const glm::dvec2 gaze :
       {glm::dvec2(960, 540), glm::dvec2(0, 0), glm::dvec2(1919.5, 1079.5),
        glm::dvec2(333.3, 777.7), glm::dvec2(-3000, 540), glm::dvec2(960, 1e5)})
    expectEqualsBruteForce(display, gaze, 1.0);
  expectEqualsBruteForce(display, {960, 540}, 1.7);
}

TEST(AoRateTiles, ATileWhoseOnlyFullRatePixelLiesInsideARowIsFull) {
  // The gaze below tile (60, 20) (pixels 960..975 x 320..335), placed so
  // that the full-rate boundary passes just beyond pixel centre (968.5,
  // 335.5): the tile's nearest pixel lies inside its bottom row, not at a
  // corner, and the corners of that row are outside the boundary.
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1920, 1080});
  const double limitDeg = boundaryDeg(rateLimitCpd(display), 0.5, 1.0);
  double lo = 336.0, hi = 1079.0;  // gaze y; E to the pixel grows with it
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (display.eccentricityDeg({968.5, 335.5}, {968.0, mid}) < limitDeg - 1e-7 ? lo : hi) = mid;
  }
  const glm::dvec2 gaze(968.0, lo);
  ASSERT_LT(display.eccentricityDeg({968.5, 335.5}, gaze), limitDeg);
  ASSERT_GT(display.eccentricityDeg({960.5, 335.5}, gaze), limitDeg);
  ASSERT_GT(display.eccentricityDeg({975.5, 335.5}, gaze), limitDeg);
  const AoRateTiles tiles = classifyAoRateTiles(display, gaze, 1.0);
  EXPECT_EQ(tiles.rateOfTile(60, 20), 1);
  EXPECT_EQ(bruteForceRate(display, gaze, 1.0, 60, 20, 16), 1);
  EXPECT_EQ(tiles.rateOfTile(60, 19), 2);
}

TEST(AoRateTiles, BorderTilesArePartialAndClassifiedByTheirOwnPixels) {
  // 1283 x 725: the last column of tiles is 3 px wide, the last row 5 px.
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1283, 725});
  expectEqualsBruteForce(display, {1282.9, 724.9}, 1.0);  // on the bottom-right border pixel
  expectEqualsBruteForce(display, {1290.0, 0.0}, 1.0);    // just off the right border
  const AoRateTiles tiles = classifyAoRateTiles(display, glm::dvec2(1282.9, 724.9), 1.0);
  EXPECT_EQ(tiles.tileCount, glm::ivec2(81, 46));
  EXPECT_EQ(tiles.rateAtPixel(1282, 724), 1);
  // The top-left corner is 48.4° away; at 720p-like pixels f_d/2 = 7.14 cpd
  // is reached until E = 15.6°, f_d/4 until 34.5°: the corner is quarter rate.
  EXPECT_EQ(tiles.rateAtPixel(0, 0), 4);
}

TEST(AoRateTiles, OneByOneTarget) {
  // One pixel spanning the whole 51 cm: f_d is tiny, every eye sees more.
  DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1, 1});
  for (const glm::dvec2 gaze : {glm::dvec2(0.5, 0.5), glm::dvec2(-1e4, 0.5)}) {
    const AoRateTiles tiles = classifyAoRateTiles(display, gaze, 1.0);
    ASSERT_EQ(tiles.tileCount, glm::ivec2(1, 1));
    EXPECT_EQ(tiles.rates.size(), 1u);
    EXPECT_EQ(tiles.rateOfTile(0, 0), bruteForceRate(display, gaze, 1.0, 0, 0, 16));
  }
  EXPECT_EQ(classifyAoRateTiles(display, glm::dvec2(0.5, 0.5), 1.0).rateOfTile(0, 0), 1);
}

TEST(AoRateTiles, SevenSixtyEightyTargetOnThePaperDisplay) {
  // 8K on 51 cm at 65 cm: f_d = 0.5/(2·atan(0.5·51/7680/65)) = 85.418 cpd.
  // Full rate needs s·fc >= 42.71 cpd: E <= 0.029°, about 5 px; half rate
  // until E = 3.16°. Only the four tiles meeting at the centred gaze are full.
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({7680, 4320});
  const double fd = rateLimitCpd(display);
  EXPECT_NEAR(fd, 85.418, 0.001);
  const glm::dvec2 centre(3840, 2160);
  const AoRateTiles tiles = classifyAoRateTiles(display, centre, 1.0);
  ASSERT_EQ(tiles.tileCount, glm::ivec2(480, 270));
  EXPECT_EQ(tiles.countTiles(1), 4);
  for (int ty : {134, 135})
    for (int tx : {239, 240}) EXPECT_EQ(tiles.rateOfTile(tx, ty), 1);
  // Along the centre row the half-rate tiles end where E reaches 3.16°.
  const double halfEndDeg = boundaryDeg(fd, 0.25, 1.0);
  for (int tx = 240; tx < 480; ++tx) {
    const double nearestDeg = display.eccentricityDeg({tx * 16 + 0.5, 2159.5}, centre);
    EXPECT_EQ(tiles.rateOfTile(tx, 134) == 4, nearestDeg > halfEndDeg) << "tile column " << tx;
  }
  // A random sample of tiles against the brute force.
  std::mt19937 random(16);
  for (int i = 0; i < 400; ++i) {
    const int tx = int(random() % 480), ty = int(random() % 270);
    EXPECT_EQ(tiles.rateOfTile(tx, ty), bruteForceRate(display, centre, 1.0, tx, ty, 16))
        << "tile (" << tx << ", " << ty << ")";
  }
}

TEST(AoRateTiles, LostGazeIsFullRateAndAFarGazeIsQuarterRate) {
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({1920, 1080});
  const AoRateTiles lost = classifyAoRateTiles(display, std::nullopt, 1.0);
  EXPECT_EQ(lost.countTiles(1), 120 * 68);
  // A gaze 10^9 px away, pulled in to 10^7 px as the renderer does: every
  // pixel is nearly 90° away.
  const auto far = renderableGazePx({1e9, 1e9}, display.centrePx());
  ASSERT_TRUE(far);
  const AoRateTiles tiles = classifyAoRateTiles(display, *far, 1.0);
  EXPECT_EQ(tiles.countTiles(4), 120 * 68);
}

TEST(AoRateTiles, TileCodesMarkEachRateOverItsTilesAndTheirNeighbours) {
  AoRateTiles tiles = uniformAoRateTiles({64, 48}, 2);  // 4 x 3 tiles
  tiles.rates[1 * 4 + 1] = 1;                           // tile (1, 1) full
  tiles.rates[2 * 4 + 3] = 4;                           // tile (3, 2) quarter
  const std::vector<std::uint32_t> codes = aoRateTileCodes(tiles);
  auto code = [&](int x, int y) { return codes[static_cast<std::size_t>(y) * 4 + x]; };
  constexpr std::uint32_t full = 4, half = 8, quarter = 16;
  // Neighbour k's bit: k counts (dx, dy) in row order, dy down, (0, 0) left out.
  auto fullNeighbour = [](int k) { return 1u << (8 + k); };
  auto halfNeighbour = [](int k) { return 1u << (16 + k); };
  EXPECT_EQ(code(1, 1), 0u | full | half | halfNeighbour(0) | halfNeighbour(1) | halfNeighbour(2) |
                            halfNeighbour(3) | halfNeighbour(4) | halfNeighbour(5) |
                            halfNeighbour(6) | halfNeighbour(7));
  EXPECT_EQ(code(0, 0), 1u | full | half | halfNeighbour(4) | halfNeighbour(6) | fullNeighbour(7));
  EXPECT_EQ(code(3, 0), 1u | half | halfNeighbour(3) | halfNeighbour(5) | halfNeighbour(6));
  EXPECT_EQ(code(2, 2), 1u | full | half | quarter | fullNeighbour(0) | halfNeighbour(1) |
                            halfNeighbour(2) | halfNeighbour(3) | 0u);
  // (3, 2): left (2, 2) is half, up (3, 1) half, up-left (2, 1) half.
  EXPECT_EQ(code(3, 2),
            2u | half | quarter | halfNeighbour(0) | halfNeighbour(1) | halfNeighbour(3));
  EXPECT_EQ(code(3, 1), 1u | half | quarter | halfNeighbour(0) | halfNeighbour(1) |
                            halfNeighbour(3) | halfNeighbour(5));  // (3, 2) below is quarter
}

TEST(AoRateTiles, WorkIsTheBudgetOverTheRateSquared) {
  const DisplayGeometry display = DisplayGeometry::paper().withRenderSize({320, 180});
  const SampleBudget budget = makeSampleBudget(
      display, {40, 30},
      {.minSamples = 2, .maxSamples = 32, .scale = 1.0, .limitGrid = PixelGrid::render});
  const AoRateWork full = aoRateWork(budget, uniformAoRateTiles({320, 180}, 1));
  EXPECT_EQ(full.fullSamples, 32.0 * 320 * 180);
  EXPECT_EQ(full.multiRateSamples, full.paperSamples);
  EXPECT_EQ(full.paperSamples, meanSampleCount(budget, 320, 180) * 320 * 180);
  const AoRateWork quarter = aoRateWork(budget, uniformAoRateTiles({320, 180}, 4));
  EXPECT_EQ(quarter.multiRateSamples * 16.0, quarter.paperSamples);
}

}  // namespace
}  // namespace fovea::foveation
