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

// What one reference and one viewer need, made once and used for every test
// image compared with them (the bench and the fit compare many methods with
// one reference): the reference's spectrum, local means and maskers, the
// viewer's eccentricities and sensitivities.
class ImageComparer {
 public:
  // `reference` in displayed cd/m² (displayed_luminance.hpp), the display's
  // render size; the gaze in render pixels from the top left.
  static core::Result<ImageComparer> make(const image::GrayView& reference,
                                          const foveation::DisplayGeometry& display,
                                          glm::dvec2 gazePx,
                                          const ComparisonSettings& settings = {});

  // `test` in displayed cd/m², the reference's size.
  core::Result<Comparison> compare(const image::GrayView& test) const;

 private:
  ImageComparer(JndReference reference, JndViewer viewer, BandMaskers maskers,
                std::array<double, kJndBands> bandCpd, ComparisonSettings settings)
      : reference_(std::move(reference)),
        viewer_(std::move(viewer)),
        referenceMaskers_(std::move(maskers)),
        bandCpd_(bandCpd),
        settings_(std::move(settings)) {}

  JndReference reference_;
  JndViewer viewer_;
  BandMaskers referenceMaskers_;  // the reference's own band amplitudes
  std::array<double, kJndBands> bandCpd_;
  ComparisonSettings settings_;
};

// One comparison: ImageComparer::make(reference, …).compare(test).
core::Result<Comparison> compareImages(const image::GrayView& test,
                                       const image::GrayView& reference,
                                       const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                                       const ComparisonSettings& settings = {});

}  // namespace fovea::reference
