// Gaze-aware temporal accumulation of AO (engine/passes/ao_temporal.hpp states
// the rule; the CPU twin is engine/reference/ao_temporal_reference.cpp). Per
// pixel: reproject into last frame with the view z and the camera motion,
// read the history at the nearest texel, reject it by depth, normal, a
// budget rise (n, or with RATE_TILES the tile's rate, finer than last
// frame's there) or when none is valid, and blend with weight
// w = min(h, cap − used) ≥ 0 against the count this frame's AO holds (n, or
// with FRAME_SAMPLES the reduced count the estimator took). w == 0 copies
// this frame's AO exactly.
//
// Outputs: the AO (R16F), the weight min(1, count / cap) (R16F), and this
// frame's history slot: (AO in float, count, n, rate) and a copy of the AO
// input for next frame's rejection.
#version 450 core
#include "ao_input.glsl"
#include "ao_reproject.glsl"
#include "foveation.glsl"
#ifdef RATE_TILES
#include "ao_rate_tiles.glsl"
#endif

layout(binding = 0) uniform sampler2D aoInput;       // RGBA32F: view normal, view z (0: sky)
layout(binding = 1) uniform sampler2D currentAo;     // R16F, this frame's final AO
layout(binding = 2) uniform sampler2D lastHistory;   // RGBA32F: AO, count, n, rate
layout(binding = 3) uniform sampler2D lastGeometry;  // RGBA16F: last frame's AO input
#ifdef RATE_TILES
layout(binding = 4) uniform usampler2D aoRateTiles;  // R32UI tile codes, rows top first
#endif
#ifdef FRAME_SAMPLES
// "ao reproject"'s count h per pixel: the estimator took aoFrameSamples(n, h).
layout(binding = 5) uniform sampler2D historyCount;
#endif

layout(location = 0) out float ambientOcclusion;
layout(location = 1) out float historyWeight;
layout(location = 2) out vec4 history;
layout(location = 3) out vec4 geometry;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(aoInput, 0);
  vec4 centre = texelFetch(aoInput, pixel, 0);
  float current = texelFetch(currentAo, pixel, 0).r;
  // gl_FragCoord rows count from the bottom; the budget's from the top.
  float n = float(max(foveatedSampleCount(topLeftPixel(pixel, size.y)), 1));
  float rate = 1.0;
#ifdef RATE_TILES
  rate = float(aoRateOfCode(aoRateTileCode(aoRateTiles, pixel, size.y)));
#endif
  // The samples this frame's AO holds (fewer than n where the estimator
  // took a reduced count).
  float used = n;
#ifdef FRAME_SAMPLES
  used = aoFrameSamples(n, texelFetch(historyCount, pixel, 0).r);
#endif

  float w = 0.0;
  float past = 0.0;
  vec4 accumulated;
  if (n < fullQualitySamples &&
      aoReprojectHistory(lastHistory, lastGeometry, pixel, centre, n, rate, accumulated)) {
    w = max(min(accumulated.g, historyCap - used), 0.0);
    past = accumulated.r;
  }
  float result = w > 0.0 ? (past * w + current * used) / (w + used) : current;
  ambientOcclusion = result;
  historyWeight = min(1.0, (w + used) / historyCap);
  // n, not the samples used: next frame's budget-rise test compares budgets.
  history = vec4(result, w + used, n, rate);
  geometry = centre;
}
