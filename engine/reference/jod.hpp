#pragma once
// A quality score in JOD (just-objectionable differences: 10 = no visible
// difference, one JOD lower = 75 % of observers prefer the reference), in
// FovVideoVDP's form (Mantiuk et al., ACM TOG 40(4), 2021, Sect. 3,
// "Pooling" and "JOD regression"):
//
//   D_b(x)  = masked band difference in threshold units, to the power p
//             (jnd_masking.hpp: D_b = (|ΔC_b|·S_b / e_b)^p)
//   Q_b     = (mean_x D_b(x)^β)^(1/β)     spatial pooling (FovVideoVDP's β: 1.52134)
//   Q       = Σ_b w(f_b) · Q_b             bands (FovVideoVDP's band norm 1)
//   Q_JOD   = 10 − Q^γ                     (α folded into w)
//
// w, FovVideoVDP's per-band weight (quality_band_w), is here a function of
// the band's frequency f_b in cycles per degree at the display's centre,
// piecewise linear in log₂ f between nodes at 0.25, 0.5, …, 32 cpd: a band
// is a pixel octave, and a weight per pixel octave would mean different
// frequencies at 1280 × 720 and 640 × 360 on the same panel. The weights
// and γ are fitted on the oracle (tools/fit_jod.py, docs/metrics.md "The
// JOD score"), and β is chosen from a grid there (1 fits better than the
// paper's 1.52); p is the paper's. A still image is one frame, so
// there is no temporal pooling.
#include <array>

#include "engine/foveation/display_geometry.hpp"
#include "engine/reference/jnd.hpp"

namespace fovea::reference {

struct JodSettings {
  double spatialBeta = 1.52134;  // FovVideoVDP 1.2.0's beta; fitted(): 1
  double p = 2.4;                // the masking model's p (MaskingSettings::p)
  double exponent = 1.0;         // γ
  // w at 0.25 · 2^k cpd, k = 0 … 7; 0 everywhere: every image scores 10.
  std::array<double, 8> weightAtCpd{};
  // γ and w as tools/fit_jod.py fitted them (jod.cpp says on what).
  static JodSettings fitted();
  // w(f), linear in log₂ f between the nodes, constant beyond the ends.
  double weight(double cyclesPerDegree) const;
};

// Each band's centre frequency in cycles per degree at the display's centre.
std::array<double, kJndBands> bandCentreCpd(const foveation::DisplayGeometry& display);

// Q_b per band: the spatial Minkowski mean of D_b = d_b^p with exponent β.
std::array<double, kJndBands> pooledBandDifferences(const BandContrasts& maskedBandJnd, double p,
                                                    double beta);

// 10 − (Σ_b w(f_b)·Q_b)^γ; exactly 10 when every Q_b is 0.
double jodFromPooled(const std::array<double, kJndBands>& pooled,
                     const std::array<double, kJndBands>& bandCpd, const JodSettings& settings);

}  // namespace fovea::reference
