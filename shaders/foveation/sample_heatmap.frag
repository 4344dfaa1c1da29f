// The sample-count heat map: N per pixel from the sample-count map, on a
// blue (Nmin) -> green -> yellow -> red (Nmax) ramp, with a thin dark line
// wherever the count changes so the rings of equal N show.
#version 450 core

layout(binding = 0) uniform usampler2D samples;
layout(location = 0) out vec4 colour;
uniform int minSamples;
uniform int maxSamples;

vec3 ramp(float t) {
  const vec3 stops[4] = vec3[](vec3(0.1, 0.2, 0.8), vec3(0.1, 0.75, 0.3), vec3(0.95, 0.85, 0.1),
                               vec3(0.85, 0.1, 0.1));
  float x = clamp(t, 0.0, 1.0) * 3.0;
  int i = min(int(x), 2);
  return mix(stops[i], stops[i + 1], x - float(i));
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(samples, 0) - 1;
  uint n = texelFetch(samples, p, 0).r;
  uint right = texelFetch(samples, min(p + ivec2(1, 0), last), 0).r;
  uint up = texelFetch(samples, min(p + ivec2(0, 1), last), 0).r;
  float span = float(max(maxSamples - minSamples, 1));
  vec3 c = ramp((float(n) - float(minSamples)) / span);
  if (n != right || n != up) c *= 0.35;
  colour = vec4(c, 1.0);
}
