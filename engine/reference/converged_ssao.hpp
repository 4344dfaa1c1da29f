#pragma once
// Converged SSAO, the reference `fovea bench` measures sampling error
// against: the CPU SSAO reference (ssao_reference.hpp) averaged over many
// kernel samples — consecutive 64-sample slices of the same Halton sequence
// the GPU kernel is a prefix of, with the same rotation noise — then the CPU
// bilateral blur. Against it, a method's error is SSAO's sampling error
// alone, without the screen-space approximation that the ray-traced
// reference also shows.
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/bilateral_blur_reference.hpp"
#include "engine/reference/gbuffer_view.hpp"
#include "engine/reference/ssao_reference.hpp"

namespace fovea::reference {

// AO per pixel, GL row order. `ssao.sampleCount` is the total number of
// kernel samples, a multiple of 64 (maxSsaoKernelSize); one count for every
// pixel (no perPixelSampleCount). Slices run on up to `threads` threads; the
// result does not depend on how many.
core::Result<std::vector<double>> convergedSsao(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const SsaoReferenceSettings& ssao,
                                                const BilateralBlurReferenceSettings& blur,
                                                int threads);

}  // namespace fovea::reference
