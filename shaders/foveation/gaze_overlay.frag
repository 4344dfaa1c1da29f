// The gaze point over an image: a ring with a dark outline at the gaze, so it
// reads on bright and dark parts alike. gazePx is top-left origin.
#version 450 core
#include "common.glsl"

layout(binding = 0) uniform sampler2D image;
layout(location = 0) out vec4 colour;
uniform vec2 gazePx;
uniform float heightPx;
uniform float ringRadiusPx;

void main() {
  vec4 base = texelFetch(image, ivec2(gl_FragCoord.xy), 0);
  // The fragment's centre, top-left origin as gazePx.
  vec2 pixel = vec2(topLeftPixel(gl_FragCoord, heightPx)) + 0.5;
  float d = abs(distance(pixel, gazePx) - ringRadiusPx);
  vec3 c = base.rgb;
  c = mix(c, vec3(0.0), smoothstep(3.5, 2.5, d));
  c = mix(c, vec3(1.0, 0.25, 0.9), smoothstep(2.0, 1.0, d));
  colour = vec4(c, 1.0);
}
