#pragma once
// Error measures that weigh where the viewer looks (docs/metrics.md):
//
// - the white spot: pixels that got the full sample count (N(E) = Nmax);
//   there GD-SSAO must equal full-frame SSAO, so its error against the
//   full-frame reference is 0;
// - eccentricity bands 0–2°, 2–5°, 5–10°, 10–20° and > 20°;
// - the visible error: the difference image low-pass filtered at each pixel
//   to the cut-off frequency fc(E) of its eccentricity (gd_csf.hpp), then
//   its RMSE — the part of the error an observer could resolve there.
//
// Images here are top row first (gazePx has its origin at the top left).
#include <array>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/image/metrics.hpp"

namespace fovea::reference {

struct BandError {
  double fromDeg = 0.0;
  double toDeg = 0.0;  // +inf for the last band
  double rmse = 0.0;
  double mae = 0.0;
  std::size_t pixels = 0;
};

inline constexpr std::array<double, 5> kBandEdgesDeg{0.0, 2.0, 5.0, 10.0, 20.0};

struct FoveatedErrors {
  double whiteSpotRmse = 0.0;
  double whiteSpotMaxAbs = 0.0;
  std::size_t whiteSpotPixels = 0;
  std::array<BandError, kBandEdgesDeg.size()> bands{};
  double visibleRmse = 0.0;
};

// Eccentricity (degrees) of every pixel centre, top row first.
std::vector<double> eccentricityMapDeg(const foveation::DisplayGeometry& display,
                                       glm::dvec2 gazePx);

// The Gaussian σ (pixels) whose response falls to ½ at fc(E) expressed in
// cycles per pixel; 0 when fc(E) is at or above the pixel grid's Nyquist
// limit (nothing finer than a pixel exists to remove).
double visibilitySigmaPx(double eccentricityDeg, double pixelsPerDegree);

// Everything about one display and gaze that the measures need, computed
// once and used for every image pair seen with that gaze (bench compares
// tens of images per gaze).
class FoveationField {
 public:
  FoveationField(const foveation::DisplayGeometry& display, glm::dvec2 gazePx);

  glm::ivec2 size() const { return size_; }
  std::span<const double> eccentricityDeg() const { return eccentricityDeg_; }

  // `values` low-pass filtered per pixel at fc(E): a stack of Gaussian blurs
  // at σ steps of 0.25 px, interpolated linearly in σ per pixel. Linear in
  // `values`, so lowPass(a) − lowPass(b) = lowPass(a − b) up to rounding.
  std::vector<double> lowPass(std::span<const double> values) const;
  std::vector<double> lowPass(const image::GrayView& image) const;

 private:
  glm::ivec2 size_;
  std::vector<double> eccentricityDeg_, sigmaPx_;
  double maxSigmaPx_ = 0.0;
};

// (a − b) low-pass filtered per pixel at fc(E).
std::vector<double> visibleDifference(const image::GrayView& a, const image::GrayView& b,
                                      const foveation::DisplayGeometry& display, glm::dvec2 gazePx);

// `whiteSpot`: 1 where the pixel had the full count, else 0 (may be empty:
// then no white-spot error). The display's render size must equal the
// images' size.
core::Result<FoveatedErrors> foveatedErrors(const image::GrayView& a, const image::GrayView& b,
                                            const foveation::DisplayGeometry& display,
                                            glm::dvec2 gazePx, std::span<const float> whiteSpot);

// The same measures from a prepared field and the images' low-passes
// (field.lowPass(a), field.lowPass(b)), for many pairs under one gaze.
core::Result<FoveatedErrors> foveatedErrors(const image::GrayView& a, const image::GrayView& b,
                                            std::span<const double> lowPassA,
                                            std::span<const double> lowPassB,
                                            const FoveationField& field,
                                            std::span<const float> whiteSpot);

}  // namespace fovea::reference
