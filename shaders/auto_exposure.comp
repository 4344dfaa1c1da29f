// Automatic exposure (engine/passes/auto_exposure.hpp): key over the
// log-average luminance of a GRID × GRID grid of the lit image's pixels.
// One work group: 256 invocations each sum GRID² / 256 logs, then the sums
// are halved in shared memory. Defines: GRID.
#version 450 core

layout(local_size_x = 256) in;
layout(binding = 0) uniform sampler2D lit;
layout(binding = 0, r32f) writeonly uniform image2D exposureOut;

uniform ivec2 outputSize;
uniform float key;
uniform float minExposure;
uniform float maxExposure;
uniform float delta;

shared float partialSums[256];

// Rec. 709 luminance; NaN and negative channels count as 0, and the
// lighting pass's 65000 clamp bounds the rest (infinity stays infinity: its
// log is +inf and the clamp below takes the exposure to its minimum).
float luminance(vec3 rgb) {
  vec3 c = mix(max(rgb, vec3(0.0)), vec3(0.0), isnan(rgb));
  return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

void main() {
  uint self = gl_LocalInvocationIndex;
  float sum = 0.0;
  for (uint k = self; k < uint(GRID * GRID); k += 256u) {
    ivec2 cell = ivec2(int(k) % GRID, int(k) / GRID);
    ivec2 pixel = ((2 * cell + 1) * outputSize) / (2 * GRID);
    sum += log(delta + luminance(texelFetch(lit, pixel, 0).rgb));
  }
  partialSums[self] = sum;
  barrier();
  for (uint stride = 128u; stride > 0u; stride >>= 1) {
    if (self < stride) partialSums[self] += partialSums[self + stride];
    barrier();
  }
  if (self == 0u) {
    float logAverage = partialSums[0] / float(GRID * GRID);
    float exposure = key / exp(logAverage);
    // NaN cannot arise (every log is finite or +inf); clamp in both directions.
    imageStore(exposureOut, ivec2(0), vec4(clamp(exposure, minExposure, maxExposure)));
  }
}
