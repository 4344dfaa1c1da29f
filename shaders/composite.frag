// The composite pass (engine/passes/composite.hpp): exposure, tone map and
// sRGB for the final view, plain encodings for the debug views. VIEW: 0 final,
// 1 AO (before or after the blur: the pass binds the one asked for), 2
// normals, 3 linear depth, 4 albedo. AUTO_EXPOSURE 1 (final only): the
// exposure is the auto-exposure pass's texel, else the uniform. The CPU twin
// is engine/reference/composite.cpp.
#version 450 core

#include "common.glsl"
#include "octahedral.glsl"
#include "tone_map.glsl"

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
