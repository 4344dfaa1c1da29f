// The JOD score (jod.hpp): spatial pooling per band and the mapping to JOD.
#include "engine/reference/jod.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::reference {

JodSettings JodSettings::fitted() {
  // Fitted by tools/fit_jod.py (least squares in JOD) on all 198 rows of
  // ../shared/oracle/fvvdp: FovVideoVDP 1.2.2's scores for 138 pairs of
  // fovea frames (1280 × 720) and 60 stimuli (640 × 360) on the paper's
  // display, 200 cd/m², 1000 : 1. β = 1 is the best of the grid 0.5, 0.75,
  // 1, 1.52 (FovVideoVDP's own), 2, 3, 4 (mean |ΔJOD| on the pairs 0.031
  // against 0.035 at 1.52). The nodes at 1 cpd and from 4 cpd up came out
  // at the search's floor (≈ 6·10⁻⁷): with Barten's CSF and exp(k·f·E),
  // the fine bands' masked differences add nothing the oracle's scores
  // need. Held-out agreement per view: docs/metrics.md, "The JOD score".
  JodSettings s;
  s.spatialBeta = 1.0;
  s.exponent = 0.480066;
  s.weightAtCpd = {0.0154531,   0.570842,    6.13645e-07, 0.0162284,
                   6.13645e-07, 6.13645e-07, 6.13645e-07, 6.13645e-07};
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
