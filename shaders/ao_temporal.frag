// Gaze-aware temporal accumulation of AO (engine/passes/ao_temporal.hpp states
// the rule; the CPU twin is engine/reference/ao_temporal_reference.cpp). Per
// pixel: reproject into last frame with the view z and the camera motion,
// read the history at the nearest texel, reject it by depth, normal, a
// budget rise (n, or with RATE_TILES the tile's rate, finer than last
// frame's there) or when none is valid, and blend with weight
// w = min(h, cap − n) ≥ 0 against this frame's n. w == 0 copies this
// frame's AO exactly.
//
// Outputs: the AO (R16F), the weight min(1, count / cap) (R16F), and this
// frame's history slot: (AO in float, count, n, rate) and a copy of the AO
// input for next frame's rejection.
#version 450 core
#include "ao_input.glsl"
#include "foveation.glsl"
#ifdef RATE_TILES
#include "ao_rate_tiles.glsl"
#endif

layout(binding = 0) uniform sampler2D aoInput;        // RGBA32F: view normal, view z (0: sky)
layout(binding = 1) uniform sampler2D currentAo;      // R16F, this frame's final AO
layout(binding = 2) uniform sampler2D lastHistory;    // RGBA32F: AO, count, n, rate
layout(binding = 3) uniform sampler2D lastGeometry;   // RGBA32F: last frame's AO input
#ifdef RATE_TILES
layout(binding = 4) uniform usampler2D aoRateTiles;  // R32UI tile codes, rows top first
#endif

layout(location = 0) out float ambientOcclusion;
layout(location = 1) out float historyWeight;
layout(location = 2) out vec4 history;
layout(location = 3) out vec4 geometry;

uniform mat4 lastViewFromView;  // last frame's view · this frame's view⁻¹
uniform int historyValid;       // 0: first frame, reset, size or projection change
uniform float historyCap;       // the cap on the accumulated count (≥ 1)
uniform float depthTolerance;   // relative view-z difference that rejects
uniform float normalCosMin;     // normal dot below which history is rejected

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 size = textureSize(aoInput, 0);
  vec4 centre = texelFetch(aoInput, pixel, 0);
  float current = texelFetch(currentAo, pixel, 0).r;
  // gl_FragCoord rows count from the bottom; the budget's from the top.
  float n = float(max(foveatedSampleCount(ivec2(pixel.x, size.y - 1 - pixel.y)), 1));
  float rate = 1.0;
#ifdef RATE_TILES
  rate = float(aoRateOfCode(aoRateTileCode(aoRateTiles, pixel, size.y)));
#endif

  float w = 0.0;
  float past = 0.0;
  if (historyValid != 0 && !isSkyTexel(centre)) {
    vec3 position = aoViewPosition(pixel, centre.w);
    vec3 previous = (lastViewFromView * vec4(position, 1.0)).xyz;
    vec2 screen = previous.z < 0.0 ? aoScreenPosition(previous) : vec2(-1.0);
    // NaN fails both comparisons: rejected.
    if (all(greaterThanEqual(screen, vec2(0.0))) && all(lessThan(screen, vec2(size)))) {
      ivec2 texel = ivec2(screen);  // nearest: the texel the point falls in
      vec4 last = texelFetch(lastGeometry, texel, 0);
      vec4 accumulated = texelFetch(lastHistory, texel, 0);
      vec3 normal = mat3(lastViewFromView) * centre.xyz;
      bool sameSurface = !isSkyTexel(last) &&
                         abs(last.w - previous.z) <= depthTolerance * -previous.z &&
                         dot(normal, last.xyz) >= normalCosMin;
      bool budgetRose = n > accumulated.b || rate < accumulated.a;
      bool finite = !any(isnan(accumulated.rg)) && !any(isinf(accumulated.rg));
      if (sameSurface && !budgetRose && finite) {
        w = max(min(accumulated.g, historyCap - n), 0.0);
        past = accumulated.r;
      }
    }
  }
  float result = w > 0.0 ? (past * w + current * n) / (w + n) : current;
  ambientOcclusion = result;
  historyWeight = min(1.0, (w + n) / historyCap);
  history = vec4(result, w + n, n, rate);
  geometry = centre;
}
