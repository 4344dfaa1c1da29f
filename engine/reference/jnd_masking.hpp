#pragma once
// Contrast masking for the JND metric: the `masked` map beside the `strict`
// one of jnd.hpp (docs/metrics.md, "Masking"). The form is FovVideoVDP's
// (Mantiuk et al., "FovVideoVDP: A visible difference predictor for wide
// field-of-view video", ACM TOG 40(4), 2021, Sect. 3, "Visual masking"),
// min-mutual masking of contrasts in threshold units:
//
//   D_b = |ΔC_b · S_b|^p / (1 + (k · M_b · S_b)^q),   M_b = min(M_b^test, M_b^ref)
//
// with p, q and k from FovVideoVDP 1.2.0's released calibration
// (fvvdp_parameters_1_2_0.json: mask_p, mask_q_sust, 10^mask_c). The masked
// JND of band b is D_b^(1/p) = |ΔC_b|·S_b / e_b, so the threshold elevation
//
//   e_b = (1 + (k · M_b · S_b)^q)^(1/p)
//
// is 1 below the knee M_b·S_b ≈ 1/k (≈ 9.4 thresholds) and rises with slope
// q/p (≈ 1.015) above it, in log–log.
//
// One change from the paper: M_b is the band's local amplitude — √(2·mean
// of C_b²) under a smoothing one band period wide — not the pointwise band
// value, because a band-pass signal crosses 0 twice a period and a pointwise
// masker would unmask every zero crossing. For a grating at the band's
// centre the amplitude is the grating's contrast exactly (the smoothing's
// zeros sit on the ripple of C_b², at twice the band's frequency). The
// coarsest band holds the mean luminance (its C_b ≈ 1 everywhere) and is not
// masked: the Weber contrast already divides by it.
#include <array>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/reference/jnd.hpp"

namespace fovea::reference {

struct MaskingSettings {
  double p = 2.4;          // mask_p
  double q = 2.43685;      // mask_q_sust (the sustained channel: still images)
  double k = 0.106209166;  // 10^mask_c, mask_c = −0.973838
};

// Per band and pixel the masker amplitude M_b (a Weber contrast, ≥ 0).
struct BandMaskers {
  glm::ivec2 size{0};
  std::array<std::vector<float>, kJndBands> amplitude;
};

// One image's local band amplitudes (its signed band contrasts smoothed).
BandMaskers bandAmplitudes(const BandContrasts& signedContrasts);

// Mutual masking: per band and pixel the smaller of the two images' amplitudes.
core::Result<BandMaskers> mutualMaskers(const BandMaskers& test, const BandMaskers& reference);

// e_b at masker amplitude `maskerThresholds` = M_b·S_b (in thresholds).
double thresholdElevation(double maskerThresholds, const MaskingSettings& settings);

// Per band and pixel the masked JND |ΔC_b|·S_b / e_b (the strict one when
// every masker is 0).
core::Result<BandContrasts> maskedBandJnd(const BandContrasts& contrasts,
                                          const BandMaskers& maskers, const JndViewer& viewer,
                                          const MaskingSettings& settings = {});

// The masked JND map: the bands of maskedBandJnd pooled per pixel with the
// viewer's Minkowski exponent, as jndMap pools the strict ones.
std::vector<float> poolBands(const BandContrasts& bandJnd, double bandBeta);

}  // namespace fovea::reference
