// ImageComparer (image_comparison.hpp): one pass over the bands feeds all
// three views of the difference.
#include "engine/reference/image_comparison.hpp"

namespace fovea::reference {

core::Result<ImageComparer> ImageComparer::make(const image::GrayView& reference,
                                                const foveation::DisplayGeometry& display,
                                                glm::dvec2 gazePx,
                                                const ComparisonSettings& settings) {
  auto ref = JndReference::make(reference, settings.jnd);
  if (!ref) return std::unexpected(ref.error());
  auto viewer = JndViewer::make(display, gazePx, ref->meanCdM2(), settings.jnd);
  if (!viewer) return std::unexpected(viewer.error());
  auto referenceBands = signedBandContrasts(ref->spectrum(), *ref);
  if (!referenceBands) return std::unexpected(referenceBands.error());
  return ImageComparer(std::move(*ref), std::move(*viewer), bandAmplitudes(*referenceBands),
                       bandCentreCpd(display), settings);
}

core::Result<Comparison> ImageComparer::compare(const image::GrayView& test) const {
  auto spectrum = JndSpectrum::make(test, "test");
  if (!spectrum) return std::unexpected(spectrum.error());
  auto contrasts = bandContrasts(*spectrum, reference_);
  if (!contrasts) return std::unexpected(contrasts.error());
  auto strict = jndMap(*contrasts, viewer_);
  if (!strict) return std::unexpected(strict.error());
  auto testBands = signedBandContrasts(*spectrum, reference_);
  if (!testBands) return std::unexpected(testBands.error());
  auto maskers = mutualMaskers(bandAmplitudes(*testBands), referenceMaskers_);
  if (!maskers) return std::unexpected(maskers.error());
  auto bands = maskedBandJnd(*contrasts, *maskers, viewer_, settings_.masking);
  if (!bands) return std::unexpected(bands.error());

  Comparison out;
  out.pooledBands = pooledBandDifferences(*bands, settings_.jod.p, settings_.jod.spatialBeta);
  out.jod = jodFromPooled(out.pooledBands, bandCpd_, settings_.jod);
  out.maskedMap = poolBands(*bands, settings_.jnd.bandBeta);
  out.strict = summarizeJnd(*strict, viewer_.eccentricityDeg(), settings_.jnd.pixelBeta);
  out.masked = summarizeJnd(out.maskedMap, viewer_.eccentricityDeg(), settings_.jnd.pixelBeta);
  out.strictMap = std::move(*strict);
  out.maskedBands = std::move(*bands);
  return out;
}

core::Result<Comparison> compareImages(const image::GrayView& test,
                                       const image::GrayView& reference,
                                       const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                                       const ComparisonSettings& settings) {
  auto comparer = ImageComparer::make(reference, display, gazePx, settings);
  if (!comparer) return std::unexpected(comparer.error());
  return comparer->compare(test);
}

}  // namespace fovea::reference
