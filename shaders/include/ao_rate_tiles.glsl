// Multi-rate AO tiles (engine/foveation/ao_rate_tiles.hpp, passes/multirate_ao.hpp):
// one R32UI code per tile of aoRateTileSizePx render pixels, rows top first.
// Bits 0-1: log2 of the tile's own rate (render pixels per AO sample along
// each axis: 1, 2 or 4); bit 2 + log2(r): rate r is computed in this tile
// (its own rate or a neighbour's). A sample of rate r at (i, j) on its grid
// of ceil(size / r) samples stands for the render pixel (r·i + r/2, r·j + r/2),
// clamped into the image: its depth, normal, budget N(E) and AO are that
// pixel's. Every coordinate here is GL's (rows from the bottom), except the
// tiles' own rows.
#ifndef FOVEA_AO_RATE_TILES_GLSL
#define FOVEA_AO_RATE_TILES_GLSL

uniform int aoRateTileSizePx;

// `pixel`: a render pixel inside the image, GL rows; `heightPx`: the image's rows.
uint aoRateTileCode(usampler2D tiles, ivec2 pixel, int heightPx) {
  ivec2 tile = ivec2(pixel.x, heightPx - 1 - pixel.y) / aoRateTileSizePx;
  return texelFetch(tiles, clamp(tile, ivec2(0), textureSize(tiles, 0) - 1), 0).r;
}

int aoRateOfCode(uint code) { return 1 << int(code & 3u); }

bool aoRateComputedIn(uint code, int rate) { return (code & (4u << uint(findLSB(rate)))) != 0u; }

// The render pixel a sample of `rate` stands for (GL rows). Samples outside
// the grid map outside the image on the low side and to its last pixel on the
// high side; callers use them only where they are inside.
ivec2 aoRateRepresentative(ivec2 samplePx, int rate, ivec2 sizePx) {
  return min(samplePx * rate + rate / 2, sizePx - 1);
}

#endif  // FOVEA_AO_RATE_TILES_GLSL
