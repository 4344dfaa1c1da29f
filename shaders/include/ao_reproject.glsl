// Temporal accumulation's reprojection and rejection (engine/passes/ao_temporal.hpp
// states the rule), shared by "ao temporal" and "ao reproject" so that both
// find the same history. Needs ao_input.glsl. Coordinates are GL's (rows
// from the bottom).
#ifndef FOVEA_AO_REPROJECT_GLSL
#define FOVEA_AO_REPROJECT_GLSL

uniform mat4 lastViewFromView;  // last frame's view · this frame's view⁻¹
uniform int historyValid;       // 0: first frame, reset, size or projection change
uniform float historyCap;       // the cap on the accumulated count (≥ 1)
uniform float depthTolerance;   // relative view-z difference that rejects
uniform float normalCosMin;     // normal dot below which history is rejected
uniform float frameSampleDivisor;  // AoTemporalSettings::frameSampleDivisor (≥ 1)
// n at or above which nothing accumulates nor is reduced (≤ the cap): the
// gaze modes' white spot, N = Nmax.
uniform float fullQualitySamples;

// The history (AO, count, n, rate) last frame left at the texel `pixel`
// reprojects to, if it is the same surface and this pixel's budget (n, and
// its tile's rate) did not rise; `centre` is the pixel's AO input texel.
bool aoReprojectHistory(sampler2D lastHistory, sampler2D lastGeometry, ivec2 pixel, vec4 centre,
                        float n, float rate, out vec4 accumulated) {
  accumulated = vec4(0.0);
  if (historyValid == 0 || isSkyTexel(centre)) return false;
  ivec2 size = textureSize(lastGeometry, 0);
  vec3 position = aoViewPosition(pixel, centre.w);
  vec3 previous = (lastViewFromView * vec4(position, 1.0)).xyz;
  vec2 screen = previous.z < 0.0 ? aoScreenPosition(previous) : vec2(-1.0);
  // NaN fails both comparisons: rejected.
  if (!(all(greaterThanEqual(screen, vec2(0.0))) && all(lessThan(screen, vec2(size)))))
    return false;
  ivec2 texel = ivec2(screen);  // nearest: the texel the point falls in
  vec4 last = texelFetch(lastGeometry, texel, 0);
  accumulated = texelFetch(lastHistory, texel, 0);
  vec3 normal = mat3(lastViewFromView) * centre.xyz;
  bool sameSurface = !isSkyTexel(last) &&
                     abs(last.w - previous.z) <= depthTolerance * -previous.z &&
                     dot(normal, last.xyz) >= normalCosMin;
  bool budgetRose = n > accumulated.b || rate < accumulated.a;
  bool finite = !any(isnan(accumulated.rg)) && !any(isinf(accumulated.rg));
  return sameSurface && !budgetRose && finite;
}

// The samples the estimator takes this frame at a pixel of budget n whose
// reprojected history holds h samples: where n < cap and the history
// already makes up the rest (h ≥ cap − n), n / divisor rounded up (≥ 1);
// elsewhere n.
float aoFrameSamples(float n, float h) {
  if (frameSampleDivisor > 1.0 && n < fullQualitySamples && h >= historyCap - n)
    return max(1.0, ceil(n / frameSampleDivisor));
  return n;
}

#endif  // FOVEA_AO_REPROJECT_GLSL
