// The GLSL twin of engine/ao/gtao_work.cpp: a pixel's budget N as slices ×
// steps per side, and the stratified noise in 0.32 fixed point (integer
// arithmetic, so the CPU reference's double gives the same values).
#ifndef FOVEA_GTAO_WORK_GLSL
#define FOVEA_GTAO_WORK_GLSL

#include "constants.glsl"

// slices = ⌈N/32⌉, steps per side = max(1, round(N / 4·slices)).
ivec2 gtaoWork(int samples) {
  int n = clamp(samples, 1, FOVEA_MAX_SAMPLES);
  int slices = (n + 31) / 32;
  return ivec2(slices, max(1, (n + 2 * slices) / (4 * slices)));
}

float gtaoFixedPointUnit(uint v) { return float(v >> 8u) * (1.0 / 16777216.0); }

// ao::bayer4: rows from the bottom.
const uint GTAO_BAYER[16] = uint[16](0u, 8u, 2u, 10u, 12u, 4u, 14u, 6u, 3u, 11u, 1u, 9u, 15u, 7u,
                                     13u, 5u);

// The Bayer entry picks the sixteenth, the R2 dither of the 4 × 4 block the
// offset inside it, the frame a golden-ratio shift (ao::gtaoSliceNoise).
uint gtaoStratifiedNoise(uint stratum, uint dither, uint frame) {
  return (stratum << 28u) + (dither >> 4u) + frame * 2654435769u;
}

// pixel: rows from the bottom (gl_FragCoord).
float gtaoSliceNoise(ivec2 pixel, uint frame) {
  uvec2 block = uvec2(pixel >> 2);
  uint stratum = GTAO_BAYER[(pixel.y & 3) * 4 + (pixel.x & 3)];
  return gtaoFixedPointUnit(
      gtaoStratifiedNoise(stratum, block.x * 3242174889u + block.y * 2447445414u, frame));
}

float gtaoStepNoise(ivec2 pixel, uint frame) {
  uvec2 block = uvec2(pixel >> 2);
  uint stratum = GTAO_BAYER[(pixel.x & 3) * 4 + (pixel.y & 3)];
  return gtaoFixedPointUnit(
      gtaoStratifiedNoise(stratum, block.x * 2447445414u + block.y * 3242174889u, frame));
}

#endif  // FOVEA_GTAO_WORK_GLSL
