// Multi-rate AO (passes/multirate_ao.hpp): one quad (two triangles, six
// vertices) per listed tile, covering the samples of the target grid's rate
// whose render pixels lie in the tile (ao_rate_tiles.glsl), so a pass shades
// only the tiles it is for.
#version 450 core
#include "ao_rate_tiles.glsl"

layout(binding = 7) uniform usampler2D aoRateTileList;
uniform int aoRateGridRate;        // render pixels per sample of the target
uniform ivec2 aoRateRenderSizePx;  // the render size the tiles cover

void main() {
  ivec2 lo, hi;
  aoRateTileSamples(aoRateListedTile(aoRateTileList, gl_InstanceID), aoRateGridRate,
                    aoRateRenderSizePx, lo, hi);
  const ivec2 corners[6] =
      ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1), ivec2(0, 1));
  const ivec2 c = corners[gl_VertexID];
  const vec2 corner = vec2(c.x == 0 ? lo.x : hi.x, c.y == 0 ? lo.y : hi.y);
  const vec2 grid = vec2((aoRateRenderSizePx + aoRateGridRate - 1) / aoRateGridRate);
  gl_Position = vec4(corner / grid * 2.0 - 1.0, 0.0, 1.0);
}
