#include "engine/reference/foveated_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/foveation/gd_csf.hpp"

namespace fovea::reference {
namespace {

constexpr double kSigmaStepPx = 0.25;

glm::dvec2 pixelCentre(int x, int y) { return {x + 0.5, y + 0.5}; }

std::vector<double> difference(const image::GrayView& a, const image::GrayView& b) {
  std::vector<double> diff(a.values.size());
  for (std::size_t i = 0; i < diff.size(); ++i)
    diff[i] = static_cast<double>(a.values[i]) - b.values[i];
  return diff;
}

}  // namespace

std::vector<double> eccentricityMapDeg(const foveation::DisplayGeometry& display,
                                       glm::dvec2 gazePx) {
  const FoveationField field(display, gazePx);
  return {field.eccentricityDeg().begin(), field.eccentricityDeg().end()};
}

double visibilitySigmaPx(double eccentricityDeg, double pixelsPerDegree) {
  const double cyclesPerPx = foveation::cutoffFrequencyCpd(eccentricityDeg) / pixelsPerDegree;
  if (!(cyclesPerPx < 0.5)) return 0.0;
  // Gaussian response exp(−2π²σ²f²) = ½ at f = fc.
  return std::sqrt(std::numbers::ln2 / 2.0) / (std::numbers::pi * cyclesPerPx);
}

FoveationField::FoveationField(const foveation::DisplayGeometry& display, glm::dvec2 gazePx)
    : size_(display.renderPx) {
  const std::size_t n = static_cast<std::size_t>(size_.x) * static_cast<std::size_t>(size_.y);
  eccentricityDeg_.resize(n);
  sigmaPx_.resize(n);
  for (int y = 0; y < size_.y; ++y)
    for (int x = 0; x < size_.x; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * size_.x + x;
      const glm::dvec2 p = pixelCentre(x, y);
      eccentricityDeg_[i] = display.eccentricityDeg(p, gazePx);
      sigmaPx_[i] = visibilitySigmaPx(eccentricityDeg_[i], display.pixelsPerDegree(p));
      maxSigmaPx_ = std::max(maxSigmaPx_, sigmaPx_[i]);
    }
}

std::vector<double> FoveationField::lowPass(std::span<const double> values) const {
  const std::size_t n = values.size();
  // Blur stack: level k has σ = k·step; a pixel mixes the two levels around
  // its σ. Cheaper than a per-pixel kernel and exact at the levels.
  const int levels = static_cast<int>(std::ceil(maxSigmaPx_ / kSigmaStepPx)) + 1;
  std::vector<double> out(n, 0.0);
  std::vector<double> lower(values.begin(), values.end());  // level 0: σ = 0
  for (int k = 1; k <= levels; ++k) {
    std::vector<double> upper = image::gaussianBlur(values, size_.x, size_.y, k * kSigmaStepPx);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = sigmaPx_[i] / kSigmaStepPx - (k - 1);
      if (t < 0.0 || t > 1.0) continue;
      out[i] = (1.0 - t) * lower[i] + t * upper[i];
    }
    lower = std::move(upper);
  }
  return out;
}

std::vector<double> FoveationField::lowPass(const image::GrayView& image) const {
  const std::vector<double> values(image.values.begin(), image.values.end());
  return lowPass(values);
}

std::vector<double> visibleDifference(const image::GrayView& a, const image::GrayView& b,
                                      const foveation::DisplayGeometry& display,
                                      glm::dvec2 gazePx) {
  return FoveationField(display, gazePx).lowPass(difference(a, b));
}

namespace {

// Everything but the visible RMSE, which the callers get their own way.
FoveatedErrors bandAndWhiteSpotErrors(const image::GrayView& a, const image::GrayView& b,
                                      std::span<const double> eccentricity,
                                      std::span<const float> whiteSpot) {
  const std::size_t n = a.values.size();
  FoveatedErrors e;
  if (!whiteSpot.empty()) {
    e.whiteSpotRmse = image::rmse(a, b, whiteSpot);
    e.whiteSpotMaxAbs = image::maxAbsoluteError(a, b, whiteSpot);
    e.whiteSpotPixels = static_cast<std::size_t>(
        std::count_if(whiteSpot.begin(), whiteSpot.end(), [](float v) { return v > 0.0f; }));
  }
  std::array<double, kBandEdgesDeg.size()> squared{}, absolute{};
  for (std::size_t band = 0; band < kBandEdgesDeg.size(); ++band) {
    e.bands[band].fromDeg = kBandEdgesDeg[band];
    e.bands[band].toDeg = band + 1 < kBandEdgesDeg.size() ? kBandEdgesDeg[band + 1]
                                                          : std::numeric_limits<double>::infinity();
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto upper =
        std::upper_bound(kBandEdgesDeg.begin(), kBandEdgesDeg.end(), eccentricity[i]);
    const std::size_t band = static_cast<std::size_t>(upper - kBandEdgesDeg.begin()) - 1;
    const double d = static_cast<double>(a.values[i]) - b.values[i];
    squared[band] += d * d;
    absolute[band] += std::abs(d);
    ++e.bands[band].pixels;
  }
  for (std::size_t band = 0; band < kBandEdgesDeg.size(); ++band) {
    const auto count = static_cast<double>(e.bands[band].pixels);
    if (count == 0.0) continue;
    e.bands[band].rmse = std::sqrt(squared[band] / count);
    e.bands[band].mae = absolute[band] / count;
  }
  return e;
}

core::Result<void> checkInputs(const image::GrayView& a, const image::GrayView& b,
                               glm::ivec2 renderPx, std::span<const float> whiteSpot) {
  if (auto same = image::checkSameSize(a, b); !same) return std::unexpected(same.error());
  if (renderPx != glm::ivec2(a.width, a.height))
    return core::fail("foveated metrics: the display renders ", renderPx.x, "x", renderPx.y,
                      " but the images are ", a.width, "x", a.height);
  if (!whiteSpot.empty() && whiteSpot.size() != a.values.size())
    return core::fail("foveated metrics: the white-spot mask holds ", whiteSpot.size(),
                      " values, expected ", a.values.size());
  return {};
}

}  // namespace

core::Result<FoveatedErrors> foveatedErrors(const image::GrayView& a, const image::GrayView& b,
                                            const foveation::DisplayGeometry& display,
                                            glm::dvec2 gazePx, std::span<const float> whiteSpot) {
  if (auto ok = checkInputs(a, b, display.renderPx, whiteSpot); !ok)
    return std::unexpected(ok.error());
  const FoveationField field(display, gazePx);
  FoveatedErrors e = bandAndWhiteSpotErrors(a, b, field.eccentricityDeg(), whiteSpot);
  const auto visible = field.lowPass(difference(a, b));
  double sum = 0.0;
  for (double v : visible) sum += v * v;
  e.visibleRmse = std::sqrt(sum / static_cast<double>(visible.size()));
  return e;
}

core::Result<FoveatedErrors> foveatedErrors(const image::GrayView& a, const image::GrayView& b,
                                            std::span<const double> lowPassA,
                                            std::span<const double> lowPassB,
                                            const FoveationField& field,
                                            std::span<const float> whiteSpot) {
  if (auto ok = checkInputs(a, b, field.size(), whiteSpot); !ok) return std::unexpected(ok.error());
  if (lowPassA.size() != a.values.size() || lowPassB.size() != a.values.size())
    return core::fail("foveated metrics: low-passed images hold ", lowPassA.size(), " and ",
                      lowPassB.size(), " values, expected ", a.values.size());
  FoveatedErrors e = bandAndWhiteSpotErrors(a, b, field.eccentricityDeg(), whiteSpot);
  double sum = 0.0;
  for (std::size_t i = 0; i < lowPassA.size(); ++i) {
    const double d = lowPassA[i] - lowPassB[i];
    sum += d * d;
  }
  e.visibleRmse = std::sqrt(sum / static_cast<double>(lowPassA.size()));
  return e;
}

}  // namespace fovea::reference
