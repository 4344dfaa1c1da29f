#pragma once
// The converged-SSAO reference of `fovea bench`: the CPU SSAO reference
// (engine/reference/ssao_reference.hpp) averaged over `samples` kernel
// samples — consecutive 64-sample slices of the same Halton sequence the GPU
// kernel is a prefix of — then the CPU bilateral blur. Against it, a
// method's error is SSAO's sampling error alone, without the screen-space
// approximation that the ray-traced reference also shows.
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/passes/bilateral_blur.hpp"
#include "engine/passes/ssao.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::tools {

// GL row order; `samples` a multiple of 64. Slices run on `threads` threads.
core::Result<std::vector<double>> convergedSsao(const reference::GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const passes::SsaoSettings& ssao,
                                                const passes::BilateralBlurSettings& blur,
                                                int samples, int threads);

}  // namespace fovea::tools
