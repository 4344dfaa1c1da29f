// "ao reproject" (engine/passes/ao_temporal.hpp, frameSampleDivisor > 1):
// before the estimator, the accumulated count h of each pixel's reprojected
// history (0 where it is rejected), for the SSAO variant that takes fewer
// samples where the history already makes up the rest (aoFrameSamples).
#version 450 core
#include "ao_input.glsl"
#include "ao_reproject.glsl"
#include "foveation.glsl"
#ifdef RATE_TILES
#include "ao_rate_tiles.glsl"
#endif

layout(binding = 0) uniform sampler2D aoInput;       // RGBA32F: view normal, view z (0: sky)
layout(binding = 2) uniform sampler2D lastHistory;   // RGBA32F: AO, count, n, rate
layout(binding = 3) uniform sampler2D lastGeometry;  // RGBA16F: last frame's AO input
#ifdef RATE_TILES
layout(binding = 4) uniform usampler2D aoRateTiles;  // R32UI tile codes, rows top first
#endif

layout(location = 0) out float historyCount;  // R16F: integers to 2048 are exact

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(aoInput, 0);
  vec4 centre = texelFetch(aoInput, pixel, 0);
  float n = float(max(foveatedSampleCount(topLeftPixel(pixel, size.y)), 1));
  float rate = 1.0;
#ifdef RATE_TILES
  rate = float(aoRateOfCode(aoRateTileCode(aoRateTiles, pixel, size.y)));
#endif
  vec4 accumulated;
  historyCount =
      aoReprojectHistory(lastHistory, lastGeometry, pixel, centre, n, rate, accumulated)
          ? accumulated.g
          : 0.0;
}
