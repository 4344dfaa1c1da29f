#pragma once
// A perceptual error map in just-noticeable differences (JND), from the
// paper's own threshold model (Sect. 3.1, Peli et al.):
//
//   C_t(E, f) = C_t(0, f) · exp(k · f · E)
//
// with C_t(0, f) = 1 / S(f), S Barten's foveal CSF (contrast_sensitivity.hpp).
// docs/metrics.md "What the viewer sees" derives every step:
//
// 1. The difference test − reference of displayed luminance (cd/m²,
//    displayed_luminance.hpp) is split into kJndBands isotropic octave bands
//    in the frequency domain: raised-cosine windows in log₂ f centred at
//    f_b = 0.5 · 2⁻ᵇ cycles per pixel, which sum to 1 at every frequency, so
//    a grating at a band's centre lies in that band alone. The coarsest band
//    holds everything below its centre, the mean included; the finest
//    everything above its centre.
// 2. Each band's value is a Weber contrast against the reference's local
//    mean: the reference under a Gaussian whose gain at the band's centre is
//    1 % (Peli's band-limited contrast, with a kernel that cannot ring below
//    0 at an edge), floored at the display's black level and at a tenth of
//    the coarsest band's mean there (veiling glare in the eye).
// 3. Each band's contrast is divided by C_t(E, f) at the pixel's
//    eccentricity E from the gaze and the band's frequency there,
//    f = f_b · pixels per degree (the pixel's own, which shrinks off-axis).
// 4. Bands are pooled per pixel with a Minkowski sum of exponent β.
//
// Borders: each image is extended by mirror reflection before the transform,
// as a filter with reflecting borders sees it. Images are top row first;
// gazePx has its origin at the top left, as DisplayGeometry's.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/image/metrics.hpp"
#include "engine/reference/fft.hpp"
#include "engine/reference/foveated_metrics.hpp"

namespace fovea::reference {

struct JndBandPlan;  // jnd_bands.cpp: the padded transform and band windows
class JndReference;

inline constexpr int kJndBands = 7;  // 0.5 … 1/128 cycles per pixel

// Band b's centre frequency in cycles per pixel: 0.5 · 2^−b.
double jndBandCentreCyclesPerPx(int band);

struct JndSettings {
  // Peli's eccentricity constant, per cycle per degree per degree. The paper
  // gives 0.030 to 0.057; the default is the middle, and the bench reports
  // both ends as the band of uncertainty.
  double k = 0.0435;
  double bandBeta = 4.0;   // Minkowski exponent across bands, per pixel
  double pixelBeta = 4.0;  // Minkowski exponent across pixels ("pooled JND")
  double blackCdM2 = 0.2;  // floor of the local mean (the display's black)
};

// |band contrast| per band and pixel of one test image against one
// reference: what does not depend on the gaze, computed once per pair.
struct BandContrasts {
  glm::ivec2 size{0};
  std::array<std::vector<float>, kJndBands> contrast;
};

// One image's mirror-padded transform. The transform is linear, so a test
// image's spectrum is made once and compared with every reference of its
// size (the bench compares each AO image with three references).
class JndSpectrum {
 public:
  // `luminance` in cd/m², every value finite and ≥ 0; `what` names the
  // image in errors ("test", "reference").
  static core::Result<JndSpectrum> make(const image::GrayView& luminance,
                                        const char* what = "test");

  glm::ivec2 size() const { return size_; }

 private:
  glm::ivec2 size_{0};
  double meanCdM2_ = 0.0;
  std::vector<Complex> spectrum_;  // transposed layout (fft.hpp)
  std::shared_ptr<const JndBandPlan> plan_;

  friend class JndReference;
  friend core::Result<BandContrasts> bandContrasts(const JndSpectrum&, const JndReference&);
  friend core::Result<BandContrasts> signedBandContrasts(const JndSpectrum&, const JndReference&);
};

// The reference's spectrum, local means per band and mean luminance,
// computed once and used for every test image compared with it.
class JndReference {
 public:
  // `luminance` in cd/m², every value finite and ≥ 0.
  static core::Result<JndReference> make(const image::GrayView& luminance,
                                         const JndSettings& settings = {});

  glm::ivec2 size() const { return spectrum_.size(); }
  const JndSpectrum& spectrum() const { return spectrum_; }
  double meanCdM2() const { return spectrum_.meanCdM2_; }
  // The local mean band `band`'s contrast divides by (already floored).
  std::span<const float> localMean(int band) const { return localMean_[band]; }

 private:
  JndSpectrum spectrum_;
  std::array<std::vector<float>, kJndBands> localMean_;

  friend core::Result<BandContrasts> bandContrasts(const JndSpectrum&, const JndReference&);
  friend core::Result<BandContrasts> signedBandContrasts(const JndSpectrum&, const JndReference&);
};

// The test image's band contrasts against the reference (the same size).
core::Result<BandContrasts> bandContrasts(const JndSpectrum& test, const JndReference& reference);
// `test` in cd/m², the reference's size, every value finite and ≥ 0.
core::Result<BandContrasts> bandContrasts(const image::GrayView& test,
                                          const JndReference& reference);
// One image's own band contrasts, signed: band b of `image` over the
// reference's local mean (not of a difference). The masked map's maskers
// (jnd_masking.hpp) are made from them.
core::Result<BandContrasts> signedBandContrasts(const JndSpectrum& image,
                                                const JndReference& reference);

// What depends on the viewer: per pixel its eccentricity and, per band, the
// contrast sensitivity 1 / C_t(E, f) at that pixel. Adapted to
// `adaptingCdM2` (the bench: the reference frame's mean luminance).
class JndViewer {
 public:
  static core::Result<JndViewer> make(const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                                      double adaptingCdM2, const JndSettings& settings = {});

  glm::ivec2 size() const { return size_; }
  const JndSettings& settings() const { return settings_; }
  std::span<const double> eccentricityDeg() const { return eccentricityDeg_; }
  std::span<const float> sensitivity(int band) const { return sensitivity_[band]; }

 private:
  glm::ivec2 size_{0};
  JndSettings settings_;
  std::vector<double> eccentricityDeg_;
  std::array<std::vector<float>, kJndBands> sensitivity_;
};

// JND per pixel: (Σ_b (|c_b| · S_b)^β)^(1/β).
core::Result<std::vector<float>> jndMap(const BandContrasts& contrasts, const JndViewer& viewer);

struct JndStats {
  double p99 = 0.0;  // 99th percentile (nearest rank)
  double max = 0.0;
  double shareAbove1 = 0.0;  // fraction of pixels with JND > 1
  double mean = 0.0;
  double pooled = 0.0;  // (mean JND^β)^(1/β), β = pixelBeta
  std::size_t pixels = 0;
};

// The 0–2°, 2–5°, 5–10°, 10–20° and > 20° bands of foveated_metrics.hpp.
inline constexpr std::size_t kJndEccentricityBands = kBandEdgesDeg.size();

struct JndSummary {
  JndStats all;
  std::array<JndStats, kJndEccentricityBands> byEccentricity{};
};

JndSummary summarizeJnd(std::span<const float> map, std::span<const double> eccentricityDeg,
                        double pixelBeta);

// Everything at once, for one pair and one viewer.
struct JndResult {
  std::vector<float> map;
  JndSummary summary;
};
core::Result<JndResult> jnd(const image::GrayView& test, const image::GrayView& reference,
                            const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                            const JndSettings& settings = {});

}  // namespace fovea::reference
