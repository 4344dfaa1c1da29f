// Render-graph test, pass 2: reads pass 1's texture at the pixel and at its
// right neighbour (clamped at the edge) and writes 3 * here + right.
#version 450 core

layout(binding = 0) uniform usampler2D pattern;
layout(location = 0) out uint value;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(pattern, 0) - 1;
  uint here = texelFetch(pattern, p, 0).r;
  uint right = texelFetch(pattern, min(p + ivec2(1, 0), last), 0).r;
  value = here * SCALE + right;
}
