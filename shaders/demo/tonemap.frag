// The demo frame's second pass: the engine's tone map (tone_map.glsl) of the
// exposed HDR colour and the sRGB transfer function, into an 8-bit target.
#version 450 core
#include "common.glsl"
#include "tone_map.glsl"

layout(binding = 0) uniform sampler2D hdr;
layout(location = 0) out vec4 colour;

uniform float exposure;

void main() {
  vec3 linear = texelFetch(hdr, ivec2(gl_FragCoord.xy), 0).rgb * exposure;
  colour = vec4(linearToSrgb(toneMapNeutral(linear)), 1.0);
}
