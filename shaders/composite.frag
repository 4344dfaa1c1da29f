// The composite pass (engine/passes/composite.hpp): tone map and sRGB for the
// final view, plain encodings for the debug views. VIEW: 0 final, 1 AO (before
// or after the blur: the pass binds the one asked for), 2 normals, 3 linear
// depth, 4 albedo. The CPU twin is engine/reference/composite.cpp.
#version 450 core

#include "common.glsl"
#include "octahedral.glsl"

layout(binding = 0) uniform sampler2D source;

uniform float exposure;
uniform float nearM;
uniform float depthScale;

layout(location = 0) out vec4 outColor;

// 1 − exp(−e·x): no division, so infinity maps to 1; NaN (never expected,
// but a broken input must not reach the picture) maps to 0.
vec3 toneMap(vec3 hdr) {
  vec3 x = max(hdr, vec3(0.0));
  x = mix(x, vec3(0.0), isnan(hdr));
  return 1.0 - exp(-exposure * x);
}

void main() {
  vec4 texel = texelFetch(source, ivec2(gl_FragCoord.xy), 0);
  vec3 color;
#if VIEW == 0
  color = linearToSrgb(toneMap(texel.rgb));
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
