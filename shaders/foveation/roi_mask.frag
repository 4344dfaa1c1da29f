// The region-of-interest mask (paper Fig. 4, right): grey level n(E), white
// where n = 1. Written as plain values (no transfer function).
#version 450 core
#include "foveation.glsl"

layout(location = 0) out vec4 colour;
uniform float heightPx;

void main() {
  float n = foveaNormalizedResolution(topLeftPixel(gl_FragCoord, heightPx));
  colour = vec4(vec3(n), 1.0);
}
