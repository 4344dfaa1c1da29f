#pragma once
// Multi-rate foveated AO (issue 16, item 1): which screen tiles may compute
// their AO on a coarser grid. The model of gd_csf.hpp says the viewer cannot
// see AO detail above s·fc(E) cycles per degree. The render grid holds
// patterns up to f_d; a grid of half (a quarter) the resolution holds up to
// f_d/2 (f_d/4). So a pixel whose s·fc(E) stays below f_d/2 loses nothing
// visible at half rate, and one below f_d/4 at quarter rate.
//
// A tile of kAoRateTileSizePx × kAoRateTileSizePx render pixels takes the
// rate its most demanding pixel needs (conservative): the largest s·fc(E)
// over its pixel centres, i.e. fc at the smallest eccentricity in it.
//
//   rate 1 (full)     where max s·fc(E) >= f_d/2
//   rate 2 (half)     where f_d/4 <= max s·fc(E) < f_d/2
//   rate 4 (quarter)  where max s·fc(E) < f_d/4
//
// f_d here is rateLimitCpd: the render grid's Nyquist limit (half its pixels
// per degree) at the screen centre, along the axis whose pixels subtend the
// larger angle. Pixels shrink in angle away from the centre (the eye sits on
// the centre's axis), so this is the smallest limit anywhere on the screen
// and any axis: using it never gives a tile a coarser rate than its own
// pixels' limit would.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/sample_budget.hpp"

namespace fovea::foveation {

// 16 × 16: a whole number of 4 × 4 quarter-rate samples, and the same tile
// as the light culling's.
inline constexpr int kAoRateTileSizePx = 16;

// Render pixels per AO sample along each axis.
inline constexpr int kAoRateFull = 1;
inline constexpr int kAoRateHalf = 2;
inline constexpr int kAoRateQuarter = 4;

struct AoRateTiles {
  glm::ivec2 targetPx{0};  // the render target the tiles cover
  int tileSizePx = kAoRateTileSizePx;
  glm::ivec2 tileCount{0};  // ceil(targetPx / tileSizePx); border tiles are partial
  // One rate per tile (1, 2 or 4), rows top first (origin top-left, +y down).
  std::vector<std::uint8_t> rates;

  int rateOfTile(int tileX, int tileY) const;
  int rateAtPixel(int x, int y) const;  // pixel origin top-left
  // How many tiles have `rate`.
  int countTiles(int rate) const;
};

// f_d of the classification (see above), cycles per degree.
double rateLimitCpd(const DisplayGeometry& display);

// The rate for a largest cut-off `scaledCutoffCpd` (= s·fc(E)) under `limitCpd`.
int aoRateForCutoff(double scaledCutoffCpd, double limitCpd);

// The tiles of display.renderPx (at least 1 × 1) for a gaze at `gazePx`
// (render pixels, origin top-left, any finite position, on or off the
// screen; a far one should first go through renderableGazePx). No gaze
// (lost, or full quality in force): every tile is full rate. `scale` is s.
AoRateTiles classifyAoRateTiles(const DisplayGeometry& display, std::optional<glm::dvec2> gazePx,
                                double scale, int tileSizePx = kAoRateTileSizePx);

// Every tile `rate` (for tests and for uniform alternatives).
AoRateTiles uniformAoRateTiles(glm::ivec2 targetPx, int rate, int tileSizePx = kAoRateTileSizePx);

// What the GPU reads per tile (passes/multirate_ao, shaders/include/
// ao_rate_tiles.glsl):
//   bits 0-1   log2 of the tile's own rate;
//   bits 2-4   bit 2 + log2(r) set when rate r is computed in this tile: it
//              is the tile's own rate or one of its 8 neighbours'. What a
//              pixel of rate r reads lies within 3 samples of rate r (the
//              upsampling's 2 x 2, the blur's window of 2 behind: 12 render
//              pixels at quarter rate) and a coarser tile blends into a
//              finer neighbour's AO only within half a tile of it, so
//              computing each rate over its tiles and their neighbours gives
//              every pixel all the samples it reads;
//   bits 8-15  neighbour k is full rate, bits 16-23 neighbour k is half
//              rate, k = 0..7 over (dx, dy) in row order, dy down:
//              (-1,-1) (0,-1) (1,-1) (-1,0) (1,0) (-1,1) (0,1) (1,1). A
//              coarser tile blends towards a finer neighbour's AO near it,
//              so the rate changes without a step.
std::vector<std::uint32_t> aoRateTileCodes(const AoRateTiles& tiles);

// The spatial work of the AO estimator in samples per frame (the blur and
// upsampling left out): the paper's sum over pixels of N(E), this model's
// sum of N(E) / rate², and full-frame SSAO's Nmax per pixel.
struct AoRateWork {
  double paperSamples = 0.0;
  double multiRateSamples = 0.0;
  double fullSamples = 0.0;
};
AoRateWork aoRateWork(const SampleBudget& budget, const AoRateTiles& tiles);

}  // namespace fovea::foveation
