#pragma once
// The bilateral blur (shaders/bilateral_blur.comp) in plain C++ and double
// precision, written separately from the shader. It reads the G-buffer
// (depth, decoded normals) and rebuilds each neighbour's position from depth,
// one pixel at a time; the shader reads the decoded AO input and blurs a
// 4 × 4 block per invocation, which the result does not depend on.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

struct BilateralBlurReferenceSettings {
  double relativeDepthThreshold = 0.02;  // tangent-plane distance / view depth giving weight 0
  double normalThresholdDeg = 30.0;      // normal angle giving weight 0
};

core::Result<std::vector<double>> bilateralBlurReference(
    const GBufferView& gbuffer, const glm::mat4& projection, std::span<const double> ao,
    const BilateralBlurReferenceSettings& settings);

}  // namespace fovea::reference
