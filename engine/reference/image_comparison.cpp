// compareImages (image_comparison.hpp): one pass over the bands feeds all
// three views of the difference.
#include "engine/reference/image_comparison.hpp"

namespace fovea::reference {

core::Result<Comparison> compareImages(const image::GrayView& test,
                                       const image::GrayView& reference,
                                       const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                                       const ComparisonSettings& settings) {
  auto ref = JndReference::make(reference, settings.jnd);
  if (!ref) return std::unexpected(ref.error());
  auto spectrum = JndSpectrum::make(test, "test");
  if (!spectrum) return std::unexpected(spectrum.error());
  auto contrasts = bandContrasts(*spectrum, *ref);
  if (!contrasts) return std::unexpected(contrasts.error());
  auto viewer = JndViewer::make(display, gazePx, ref->meanCdM2(), settings.jnd);
  if (!viewer) return std::unexpected(viewer.error());
  auto strict = jndMap(*contrasts, *viewer);
  if (!strict) return std::unexpected(strict.error());
  auto maskers = mutualMaskers(*spectrum, *ref);
  if (!maskers) return std::unexpected(maskers.error());
  auto bands = maskedBandJnd(*contrasts, *maskers, *viewer, settings.masking);
  if (!bands) return std::unexpected(bands.error());

  Comparison out;
  out.pooledBands = pooledBandDifferences(*bands, settings.jod.p, settings.jod.spatialBeta);
  out.jod = jodFromPooled(out.pooledBands, bandCentreCpd(display), settings.jod);
  out.maskedMap = poolBands(*bands, settings.jnd.bandBeta);
  out.strict = summarizeJnd(*strict, viewer->eccentricityDeg(), settings.jnd.pixelBeta);
  out.masked = summarizeJnd(out.maskedMap, viewer->eccentricityDeg(), settings.jnd.pixelBeta);
  out.strictMap = std::move(*strict);
  out.maskedBands = std::move(*bands);
  return out;
}

}  // namespace fovea::reference
