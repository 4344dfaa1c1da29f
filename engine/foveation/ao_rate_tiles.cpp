#include "engine/foveation/ao_rate_tiles.hpp"

#include <algorithm>
#include <bit>
#include <cassert>
#include <limits>

#include "engine/foveation/gd_csf.hpp"

namespace fovea::foveation {
namespace {

glm::ivec2 tileCountFor(glm::ivec2 targetPx, int tileSizePx) {
  return (glm::max(targetPx, glm::ivec2(1)) + (tileSizePx - 1)) / tileSizePx;
}

// The smallest eccentricity over the pixel centres of each tile, in degrees.
//
// Along one row of pixel centres the eye→pixel rays sweep an arc of less
// than 180° of one great circle, and the angle from a fixed ray to points of
// a great circle has one minimum and one maximum, half a turn apart. So on
// the row either E falls then rises (the arc holds the minimum), or it rises
// then falls (it holds the maximum), or it is monotone: the smallest E of a
// segment of the row is at the segment's ends or at the row's minimum,
// clamped into it. Three evaluations per tile and row, plus a binary search
// per row, instead of one per pixel (the 7680 × 4320 target has 33 million).
std::vector<double> smallestEccentricityPerTile(const DisplayGeometry& display, glm::dvec2 gazePx,
                                                glm::ivec2 tileCount, int tileSizePx) {
  const glm::ivec2 size = glm::max(display.renderPx, glm::ivec2(1));
  std::vector<double> smallest(static_cast<std::size_t>(tileCount.x) * tileCount.y,
                               std::numeric_limits<double>::infinity());
  for (int y = 0; y < size.y; ++y) {
    auto eccentricity = [&](int x) { return display.eccentricityDeg({x + 0.5, y + 0.5}, gazePx); };
    // A local minimum of the row: the global one if the row holds it.
    int lo = 0, hi = size.x - 1;
    while (lo < hi) {
      const int mid = lo + (hi - lo) / 2;
      if (eccentricity(mid) <= eccentricity(mid + 1)) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    const int rowMinimum = lo;
    double* row = &smallest[static_cast<std::size_t>(y / tileSizePx) * tileCount.x];
    for (int tx = 0; tx < tileCount.x; ++tx) {
      const int x0 = tx * tileSizePx;
      const int x1 = std::min(x0 + tileSizePx, size.x) - 1;
      const double e = std::min(
          {eccentricity(x0), eccentricity(x1), eccentricity(std::clamp(rowMinimum, x0, x1))});
      row[tx] = std::min(row[tx], e);
    }
  }
  return smallest;
}

}  // namespace

int AoRateTiles::rateOfTile(int tileX, int tileY) const {
  assert(tileX >= 0 && tileY >= 0 && tileX < tileCount.x && tileY < tileCount.y);
  return rates[static_cast<std::size_t>(tileY) * tileCount.x + tileX];
}

int AoRateTiles::rateAtPixel(int x, int y) const {
  return rateOfTile(x / tileSizePx, y / tileSizePx);
}

int AoRateTiles::countTiles(int rate) const {
  return static_cast<int>(std::count(rates.begin(), rates.end(), rate));
}

double rateLimitCpd(const DisplayGeometry& display) {
  const glm::dvec2 centre = display.centrePx();
  return 0.5 / std::max(display.degreesPerPixelX(centre, PixelGrid::render),
                        display.degreesPerPixelY(centre, PixelGrid::render));
}

int aoRateForCutoff(double scaledCutoffCpd, double limitCpd) {
  if (scaledCutoffCpd >= 0.5 * limitCpd) return kAoRateFull;
  if (scaledCutoffCpd >= 0.25 * limitCpd) return kAoRateHalf;
  return kAoRateQuarter;
}

AoRateTiles uniformAoRateTiles(glm::ivec2 targetPx, int rate, int tileSizePx) {
  assert(rate == kAoRateFull || rate == kAoRateHalf || rate == kAoRateQuarter);
  assert(tileSizePx >= 12 && tileSizePx % kAoRateQuarter == 0);
  AoRateTiles tiles;
  tiles.targetPx = glm::max(targetPx, glm::ivec2(1));
  tiles.tileSizePx = tileSizePx;
  tiles.tileCount = tileCountFor(targetPx, tileSizePx);
  tiles.rates.assign(static_cast<std::size_t>(tiles.tileCount.x) * tiles.tileCount.y,
                     static_cast<std::uint8_t>(rate));
  return tiles;
}

AoRateTiles classifyAoRateTiles(const DisplayGeometry& display, std::optional<glm::dvec2> gazePx,
                                double scale, int tileSizePx) {
  AoRateTiles tiles = uniformAoRateTiles(display.renderPx, kAoRateFull, tileSizePx);
  if (!gazePx) return tiles;
  const double limit = rateLimitCpd(display);
  const std::vector<double> smallest =
      smallestEccentricityPerTile(display, *gazePx, tiles.tileCount, tileSizePx);
  for (std::size_t i = 0; i < smallest.size(); ++i)
    tiles.rates[i] =
        static_cast<std::uint8_t>(aoRateForCutoff(scale * cutoffFrequencyCpd(smallest[i]), limit));
  return tiles;
}

std::vector<std::uint32_t> aoRateTileCodes(const AoRateTiles& tiles) {
  const glm::ivec2 n = tiles.tileCount;
  std::vector<std::uint32_t> codes(tiles.rates.size());
  for (int ty = 0; ty < n.y; ++ty)
    for (int tx = 0; tx < n.x; ++tx) {
      const int rate = tiles.rateOfTile(tx, ty);
      std::uint32_t code = static_cast<std::uint32_t>(std::countr_zero(unsigned(rate)));
      code |= 4u << std::countr_zero(unsigned(rate));
      int neighbour = 0;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0) continue;
          const int k = neighbour++;
          const int x = tx + dx, y = ty + dy;
          if (x < 0 || y < 0 || x >= n.x || y >= n.y) continue;
          const int other = tiles.rateOfTile(x, y);
          code |= 4u << std::countr_zero(unsigned(other));
          if (other == kAoRateFull) code |= 1u << (8 + k);
          if (other == kAoRateHalf) code |= 1u << (16 + k);
        }
      codes[static_cast<std::size_t>(ty) * n.x + tx] = code;
    }
  return codes;
}

AoRateWork aoRateWork(const SampleBudget& budget, const AoRateTiles& tiles) {
  AoRateWork work;
  for (int y = 0; y < tiles.targetPx.y; ++y)
    for (int x = 0; x < tiles.targetPx.x; ++x) {
      const double samples = sampleCountAt(budget, x, y);
      const double rate = tiles.rateAtPixel(x, y);
      work.paperSamples += samples;
      work.multiRateSamples += samples / (rate * rate);
    }
  work.fullSamples =
      static_cast<double>(budget.maxSamples) * tiles.targetPx.x * double(tiles.targetPx.y);
  return work;
}

}  // namespace fovea::foveation
