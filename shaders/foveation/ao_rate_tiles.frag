// Multi-rate AO's tiles (passes/multirate_ao.hpp): each tile coloured by its
// rate (full: red, half: yellow, quarter: blue), with a dark line on tile
// borders so the grid shows.
#version 450 core
#include "ao_rate_tiles.glsl"

layout(binding = 0) uniform usampler2D aoRateTiles;
layout(location = 0) out vec4 colour;
uniform int heightPx;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  int rate = aoRateOfCode(aoRateTileCode(aoRateTiles, pixel, heightPx));
  vec3 c = rate == 1 ? vec3(0.85, 0.15, 0.1) : rate == 2 ? vec3(0.95, 0.8, 0.15) : vec3(0.15, 0.3, 0.85);
  ivec2 inTile = topLeftPixel(pixel, heightPx) % aoRateTileSizePx;
  if (inTile.x == 0 || inTile.y == 0) c *= 0.5;
  colour = vec4(c, 1.0);
}
