#pragma once
// CPU reference of the automatic exposure (engine/passes/auto_exposure.hpp),
// written separately from shaders/auto_exposure.comp, in double: key over
// the log-average Rec. 709 luminance of a grid × grid set of pixels, pixel
// (i, j) of the grid at ((2i + 1)·w / (2·grid), (2j + 1)·h / (2·grid)) in
// integer arithmetic with rows counted from the bottom, clamped to
// [minExposure, maxExposure].
#include <span>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::reference {

struct AutoExposureReference {
  int grid = 64;
  double delta = 1e-4;  // log(δ + Y)
  double key = 0.18;
  double minExposure = 1.0 / 64.0;
  double maxExposure = 64.0;
};

// `lit`: linear RGB, top row first (as LitParts and readbacks hold it).
// Fails on a size mismatch or an empty image.
core::Result<double> autoExposure(std::span<const glm::vec3> lit, glm::ivec2 size,
                                  const AutoExposureReference& settings = {});

}  // namespace fovea::reference
