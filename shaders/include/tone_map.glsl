// The engine's tone map, shared by the composite pass and the demo frame.
// The CPU twin is reference::referenceToneMap (engine/reference/composite.cpp).
#ifndef FOVEA_TONE_MAP_GLSL
#define FOVEA_TONE_MAP_GLSL

// The Khronos PBR Neutral tone map (Khronos 3D Commerce, 2024), written from
// its published formula: below a peak of 0.76 the colour is kept, less a
// small offset (0.04, eased in below 0.08) that takes the 4 % Fresnel
// floor out of the blacks; above it the peak is compressed along 1 − d²/(x + d − 0.76),
// d = 0.24, and the colour is desaturated towards white as it compresses.
// Input: exposed linear RGB; NaN and negative channels are 0 (a broken
// input must not reach the picture) and the input is capped at 1e20, where
// the shoulder is 1 to float precision, so infinity maps to white.
vec3 toneMapNeutral(vec3 x) {
  x = mix(clamp(x, vec3(0.0), vec3(1e20)), vec3(0.0), isnan(x));
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float lowest = min(x.r, min(x.g, x.b));
  float offset = lowest < 0.08 ? lowest - 6.25 * lowest * lowest : 0.04;
  x -= offset;
  float peak = max(x.r, max(x.g, x.b));
  if (peak < startCompression) return x;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  x *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(x, vec3(newPeak), g);
}

#endif  // FOVEA_TONE_MAP_GLSL
