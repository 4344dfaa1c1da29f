#pragma once
// The SSAO pass (shaders/ssao.frag) in plain C++ and double precision, for
// tests: the same kernel, noise, bias, range check and rejection, written
// separately from the shader.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

struct SsaoReferenceSettings {
  double radiusM = 0.5;
  double biasM = 0.02;
  double biasDepthFactor = 0.005;
  int sampleCount = 32;  // ≤ kernel.size(); used where perPixelSampleCount is empty
  // Optional: a sample count per pixel (GL row order), e.g. GD-SSAO's N(E).
  std::span<const int> perPixelSampleCount;
};

// AO per pixel in [0, 1] (1 = unoccluded), GL row order. Errors on a
// malformed G-buffer, projection, kernel or settings.
core::Result<std::vector<double>> ssaoReference(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                std::span<const glm::vec3> kernel,
                                                const ao::SsaoNoise& noise,
                                                const SsaoReferenceSettings& settings);

}  // namespace fovea::reference
