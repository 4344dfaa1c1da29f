// Multi-rate AO tiles (engine/foveation/ao_rate_tiles.hpp, passes/multirate_ao.hpp):
// one R32UI code per tile of aoRateTileSizePx render pixels, rows top first.
// Bits 0-1: log2 of the tile's own rate (render pixels per AO sample along
// each axis: 1, 2 or 4); bit 2 + log2(r): rate r is computed in this tile
// (its own rate or a neighbour's). A sample of rate r on its grid of
// ceil(size / r) samples stands for one render pixel (aoRateRepresentative):
// its depth, normal, budget N(E) and AO are that pixel's. Every coordinate here is GL's (rows from the bottom), except the
// tiles' own rows. Each pass draws (or dispatches) over a list of tiles
// only: on llvmpipe, code past an early return still runs, masked, for
// every pixel it rasterises.
#ifndef FOVEA_AO_RATE_TILES_GLSL
#define FOVEA_AO_RATE_TILES_GLSL

#include "common.glsl"

uniform int aoRateTileSizePx;

// `pixel`: a render pixel inside the image, GL rows; `heightPx`: the image's rows.
uint aoRateTileCode(usampler2D tiles, ivec2 pixel, int heightPx) {
  ivec2 tile = topLeftPixel(pixel, heightPx) / aoRateTileSizePx;
  return texelFetch(tiles, clamp(tile, ivec2(0), textureSize(tiles, 0) - 1), 0).r;
}

int aoRateOfCode(uint code) { return 1 << int(code & 3u); }

bool aoRateComputedIn(uint code, int rate) { return (code & (4u << uint(findLSB(rate)))) != 0u; }

// Where the samples of `rate` sit: sample s stands for render pixel
// rate·s + offset (GL rows, clamped into the image). The grid is laid from
// the image's top-left corner, as the tiles are, so each whole tile holds
// exactly (tile size / rate)² samples: column i at pixel rate·i + rate/2,
// and the row i-th from the top at the row rate·i + rate/2 from the top.
ivec2 aoRateSampleOffset(int rate, ivec2 sizePx) {
  const int rows = (sizePx.y + rate - 1) / rate;
  // Sample row 0 (GL's bottom) is row rows − 1 from the top.
  return topLeftPixel(ivec2(rate / 2, rate * (rows - 1) + rate / 2), sizePx.y);
}

ivec2 aoRateRepresentative(ivec2 samplePx, int rate, ivec2 sizePx) {
  return clamp(samplePx * rate + aoRateSampleOffset(rate, sizePx), ivec2(0), sizePx - 1);
}

// Tile lists (passes/multirate_ao.cpp): one R32UI texel per tile, tx | ty << 16
// (ty counts rows from the top), aoRateTileListWidth texels a row; a pass
// reads its list from aoRateTileListOffset on.
uniform int aoRateTileListWidth;
uniform int aoRateTileListOffset;

ivec2 aoRateListedTile(usampler2D list, int index) {
  int k = aoRateTileListOffset + index;
  uint entry = texelFetch(list, ivec2(k % aoRateTileListWidth, k / aoRateTileListWidth), 0).r;
  return ivec2(int(entry & 0xffffu), int(entry >> 16));
}

// The samples [lo, hi) of rate `rate`'s grid (GL rows) whose render pixels
// lie in `tile` (rows counted from the top) of a sizePx image.
void aoRateTileSamples(ivec2 tile, int rate, ivec2 sizePx, out ivec2 lo, out ivec2 hi) {
  const ivec2 grid = (sizePx + rate - 1) / rate;
  const int perTile = aoRateTileSizePx / rate;
  const ivec2 fromTopLo = tile * perTile;
  const ivec2 fromTopHi = min(fromTopLo + perTile, grid);
  lo = ivec2(fromTopLo.x, grid.y - fromTopHi.y);
  hi = ivec2(fromTopHi.x, grid.y - fromTopLo.y);
}

#endif  // FOVEA_AO_RATE_TILES_GLSL
