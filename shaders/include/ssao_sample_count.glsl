// How many kernel samples a pixel uses: the one interface between the SSAO
// pass and foveation. The pass clamps the result to [1, kernel size] and
// normalises by the samples actually used, and the kernel's every prefix is
// well spread (engine/reference/ssao_kernel.hpp), so any count works.
#ifndef FOVEA_SSAO_SAMPLE_COUNT_GLSL
#define FOVEA_SSAO_SAMPLE_COUNT_GLSL

// SsaoSettings::sampleCount, set by the pass in every variant.
uniform int ssaoUniformSampleCount;

#ifdef GAZE_DEPENDENT
// ---- GD-SSAO (issue 5) goes here: N(E) from the pixel's eccentricity. ----
// Enabled through SsaoSettings::extraDefines = {{"GAZE_DEPENDENT", ""}}; its
// uniforms are set through SsaoSettings::setExtraUniforms and any textures
// through SsaoSettings::extraTextures.
int ssaoSampleCount(ivec2 pixel);  // defined by the gaze-dependent include
#else
int ssaoSampleCount(ivec2 pixel) { return ssaoUniformSampleCount; }
#endif

#endif  // FOVEA_SSAO_SAMPLE_COUNT_GLSL
