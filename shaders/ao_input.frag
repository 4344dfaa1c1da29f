// Decodes the G-buffer once per frame into the AO input (shaders/include/
// ao_input.glsl): the octahedral normal to a unit vector, reversed-Z depth
// to view z. Sky (and NaN) depth becomes 0, which every reader tests first.
#version 450 core
#include "octahedral.glsl"
#include "view_position.glsl"

layout(binding = 0) uniform sampler2D gDepth;    // DEPTH32F, reversed-Z, infinite far
layout(binding = 1) uniform sampler2D gNormals;  // RG16F, octahedral view-space normals
layout(location = 0) out vec4 aoInput;

uniform mat4 projection;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  float depth = texelFetch(gDepth, pixel, 0).r;
  if (isSkyDepth(depth)) {
    aoInput = vec4(0.0);
    return;
  }
  aoInput = vec4(octahedralDecode(texelFetch(gNormals, pixel, 0).rg),
                 viewZFromDepth(depth, projection));
}
