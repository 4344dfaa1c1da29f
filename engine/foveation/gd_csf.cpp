#include "engine/foveation/gd_csf.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::foveation {

core::Result<void> FoveationSettings::validate(const std::string& source) const {
  if (maxSamples < 1 || maxSamples > kMaxSamples)
    return core::fail(source, ": Nmax = ", maxSamples, "; expected 1 to ", kMaxSamples,
                      " (the kernel size)");
  if (minSamples < 1 || minSamples > maxSamples)
    return core::fail(source, ": Nmin = ", minSamples, "; expected 1 to Nmax (", maxSamples, ")");
  if (!std::isfinite(scale) || scale < 1.0)
    return core::fail(source, ": scale s = ", scale,
                      "; expected a finite number >= 1 (s widens the fovea)");
  return {};
}

double cutoffFrequencyCpd(double eccentricityDeg) {
  return kFovealCutoffCpd * kHalfCutoffEccentricityDeg /
         (kHalfCutoffEccentricityDeg + std::max(eccentricityDeg, 0.0));
}

double displayLimitCpd(const DisplayGeometry& display, PixelGrid grid) {
  return 0.5 * display.pixelsPerDegree(display.centrePx(), grid);
}

double normalizedResolution(double eccentricityDeg, double limitCpd, double scale) {
  return std::clamp(scale * cutoffFrequencyCpd(eccentricityDeg) / limitCpd, 0.0, 1.0);
}

int samplesForEccentricity(double eccentricityDeg, double limitCpd,
                           const FoveationSettings& settings) {
  const double n = normalizedResolution(eccentricityDeg, limitCpd, settings.scale);
  const double samples = settings.minSamples + (settings.maxSamples - settings.minSamples) * n;
  return static_cast<int>(std::floor(samples + 0.5));
}

double eccentricityThresholdDeg(int k, double limitCpd, const FoveationSettings& settings) {
  // round(x) >= k  <=>  x >= k - 1/2  <=>  n >= (k - 1/2 - Nmin) / (Nmax - Nmin)
  //                <=>  fc(E) >= n_k·f_d/s  <=>  E <= E1·E2/(n_k·f_d/s) - E2.
  const double span = settings.maxSamples - settings.minSamples;
  if (k <= settings.minSamples) return 180.0;  // every eccentricity
  if (k > settings.maxSamples || span <= 0.0) return -1.0;
  const double needed = (k - 0.5 - settings.minSamples) / span;
  const double cutoff = needed * limitCpd / settings.scale;
  return kFovealCutoffCpd * kHalfCutoffEccentricityDeg / cutoff - kHalfCutoffEccentricityDeg;
}

}  // namespace fovea::foveation
