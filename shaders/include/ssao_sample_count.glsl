// How many kernel samples a pixel uses: the one interface between the SSAO
// pass and foveation. The pass clamps the result to [1, kernel size] and
// normalises by the samples actually used, and the kernel's every prefix is
// well spread (engine/ao/ssao_kernel.hpp), so any count works.
#ifndef FOVEA_SSAO_SAMPLE_COUNT_GLSL
#define FOVEA_SSAO_SAMPLE_COUNT_GLSL

// SsaoSettings::sampleCount, set by the pass in every variant.
uniform int ssaoUniformSampleCount;

#ifdef GAZE_DEPENDENT
// GD-SSAO: N(E) from the pixel's eccentricity (shaders/include/foveation.glsl,
// uniforms from passes::setFoveationUniforms). Enabled by the define
// GAZE_DEPENDENT (passes::addGdSsaoPass).
#include "foveation.glsl"

int ssaoSampleCount(ivec2 pixel) {
  // gl_FragCoord rows count from the bottom; the budget's from the top.
  int heightPx = int(foveaHalfSizePx.y * 2.0 + 0.5);
  return foveatedSampleCount(ivec2(pixel.x, heightPx - 1 - pixel.y));
}
#else
int ssaoSampleCount(ivec2 pixel) { return ssaoUniformSampleCount; }
#endif

#endif  // FOVEA_SSAO_SAMPLE_COUNT_GLSL
