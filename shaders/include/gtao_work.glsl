// The GLSL twin of engine/ao/gtao_work.cpp: a pixel's budget N as slices ×
// steps per side, and the R2 dither noise in 0.32 fixed point (integer
// arithmetic, so the CPU reference's double gives the same values).
#ifndef FOVEA_GTAO_WORK_GLSL
#define FOVEA_GTAO_WORK_GLSL

#define GTAO_MAX_SAMPLES 64

// slices = ⌈N/8⌉, steps per side = max(1, round(N / 2·slices)).
ivec2 gtaoWork(int samples) {
  int n = clamp(samples, 1, GTAO_MAX_SAMPLES);
  int slices = (n + 7) / 8;
  return ivec2(slices, max(1, (n + slices) / (2 * slices)));
}

float gtaoFixedPointUnit(uint v) { return float(v >> 8u) * (1.0 / 16777216.0); }

// pixel: rows from the bottom (gl_FragCoord).
float gtaoSliceNoise(ivec2 pixel, uint frame) {
  return gtaoFixedPointUnit(uint(pixel.x) * 3242174889u + uint(pixel.y) * 2447445414u +
                            frame * 2654435769u);
}

float gtaoStepNoise(ivec2 pixel, uint frame) {
  return gtaoFixedPointUnit(uint(pixel.x) * 2447445414u + uint(pixel.y) * 3242174889u +
                            frame * 2654435769u);
}

#endif  // FOVEA_GTAO_WORK_GLSL
