// The composite pass (engine/passes/composite.hpp): exposure, tone map and
// sRGB for the final view, plain encodings for the debug views. VIEW: 0 final,
// 1 AO (before or after the blur: the pass binds the one asked for), 2
// normals, 3 linear depth, 4 albedo. AUTO_EXPOSURE 1 (final only): the
// exposure is the auto-exposure pass's texel, else the uniform. The CPU twin
// is engine/reference/composite.cpp.
#version 450 core

#include "common.glsl"
#include "octahedral.glsl"

layout(binding = 0) uniform sampler2D source;

#if AUTO_EXPOSURE
layout(binding = 1) uniform sampler2D autoExposure;  // 1 × 1 R32F
#endif

uniform float exposure;
uniform float nearM;
uniform float depthScale;

layout(location = 0) out vec4 outColor;

float frameExposure() {
#if AUTO_EXPOSURE
  return texelFetch(autoExposure, ivec2(0), 0).r;
#else
  return exposure;
#endif
}

// The Khronos PBR Neutral tone map (Khronos 3D Commerce, 2024), written from
// its published formula: below a peak of 0.76 the colour is kept, less a
// small offset (0.04, eased in below 0.08) that lifts the blacks' 4 %
// Fresnel floor; above it the peak is compressed along 1 − d²/(x + d − 0.76),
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

void main() {
  vec4 texel = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
  vec3 color;
#if VIEW == 0
  color = linearToSrgb(toneMapNeutral(frameExposure() * texel.rgb));
#elif VIEW == 1
  color = vec3(saturate(texel.r));
#elif VIEW == 2
  color = octahedralDecode(texel.rg) * 0.5 + 0.5;
#elif VIEW == 3
  // z / (z + s) with z = near / depth, written so that depth 0 (sky) gives 1.
  color = vec3(nearM / (nearM + depthScale * max(texel.r, 0.0)));
#elif VIEW == 4
  color = linearToSrgb(texel.rgb);
#else
#error "VIEW must be 0 to 4"
#endif
  outColor = vec4(color, 1.0);
}
