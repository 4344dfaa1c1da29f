#pragma once
// One comparison of a test image with a reference as `fovea compare` and an
// embedding engine make it: the strict JND (jnd.hpp), the masked JND
// (jnd_masking.hpp) and the JOD score pooled from the masked bands (jod.hpp),
// each summarised over the frame and per eccentricity band.
#include <array>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/image/metrics.hpp"
#include "engine/reference/jnd.hpp"
#include "engine/reference/jnd_masking.hpp"
#include "engine/reference/jod.hpp"

namespace fovea::reference {

struct ComparisonSettings {
  JndSettings jnd;
  MaskingSettings masking;
  JodSettings jod = JodSettings::fitted();
};

struct Comparison {
  double jod = 10.0;
  std::array<double, kJndBands> pooledBands{};  // Q_b of jod.hpp
  BandContrasts maskedBands;                    // d_b per band and pixel (jnd_masking.hpp)
  std::vector<float> strictMap, maskedMap;      // JND per pixel, top row first
  JndSummary strict, masked;
};

// `test` and `reference` in displayed cd/m² (displayed_luminance.hpp), the
// display's render size; the gaze in render pixels from the top left.
core::Result<Comparison> compareImages(const image::GrayView& test,
                                       const image::GrayView& reference,
                                       const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                                       const ComparisonSettings& settings = {});

}  // namespace fovea::reference
