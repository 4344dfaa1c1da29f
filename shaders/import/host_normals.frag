// Converts a host engine's normals into fovea's: view-space, octahedral in
// RG16F. Hosts store unit normals either biased into [0, 1] (RGBA8: n·0.5+0.5)
// or as floats, in world or view space (worldToView turns the former).
#version 450 core
#include "octahedral.glsl"

layout(binding = 0) uniform sampler2D hostNormals;
layout(location = 0) out vec2 encoded;
uniform int biased;  // 1: stored as n·0.5 + 0.5
uniform mat3 worldToView;

void main() {
  vec3 n = texelFetch(hostNormals, ivec2(gl_FragCoord.xy), 0).xyz;
  if (biased == 1) n = n * 2.0 - 1.0;
  encoded = octahedralEncode(normalize(worldToView * n));
}
