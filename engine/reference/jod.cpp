// The JOD score (jod.hpp): spatial pooling per band and the mapping to JOD.
#include "engine/reference/jod.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::reference {

JodSettings JodSettings::fitted() {
  JodSettings s;
  // FIT: filled in by tools/fit_jod.py.
  s.exponent = 1.0;
  s.weightAtCpd.fill(0.0);
  return s;
}

double JodSettings::weight(double cyclesPerDegree) const {
  const double k = std::clamp(std::log2(cyclesPerDegree / 0.25), 0.0,
                              static_cast<double>(weightAtCpd.size() - 1));
  const auto i = std::min(static_cast<std::size_t>(k), weightAtCpd.size() - 2);
  const double t = k - static_cast<double>(i);
  return (1.0 - t) * weightAtCpd[i] + t * weightAtCpd[i + 1];
}

std::array<double, kJndBands> bandCentreCpd(const foveation::DisplayGeometry& display) {
  std::array<double, kJndBands> out{};
  const double ppd = display.pixelsPerDegree(display.centrePx());
  for (int b = 0; b < kJndBands; ++b) out[b] = jndBandCentreCyclesPerPx(b) * ppd;
  return out;
}

std::array<double, kJndBands> pooledBandDifferences(const BandContrasts& maskedBandJnd, double p,
                                                    double beta) {
  std::array<double, kJndBands> out{};
  for (int b = 0; b < kJndBands; ++b) {
    const auto& d = maskedBandJnd.contrast[b];
    if (d.empty()) continue;
    double sum = 0.0;
    for (float v : d) sum += std::pow(static_cast<double>(v), p * beta);
    out[b] = std::pow(sum / static_cast<double>(d.size()), 1.0 / beta);
  }
  return out;
}

double jodFromPooled(const std::array<double, kJndBands>& pooled,
                     const std::array<double, kJndBands>& bandCpd, const JodSettings& settings) {
  double q = 0.0;
  for (int b = 0; b < kJndBands; ++b) q += settings.weight(bandCpd[b]) * pooled[b];
  if (q <= 0.0) return 10.0;
  return 10.0 - std::pow(q, settings.exponent);
}

}  // namespace fovea::reference
