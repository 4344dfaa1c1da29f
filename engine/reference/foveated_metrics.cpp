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

}  // namespace

std::vector<double> eccentricityMapDeg(const foveation::DisplayGeometry& display,
                                       glm::dvec2 gazePx) {
  const int w = display.renderPx.x, h = display.renderPx.y;
  std::vector<double> map(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      map[static_cast<std::size_t>(y) * w + x] = display.eccentricityDeg(pixelCentre(x, y), gazePx);
  return map;
}

double visibilitySigmaPx(double eccentricityDeg, double pixelsPerDegree) {
  const double cyclesPerPx = foveation::cutoffFrequencyCpd(eccentricityDeg) / pixelsPerDegree;
  if (!(cyclesPerPx < 0.5)) return 0.0;
  // Gaussian response exp(−2π²σ²f²) = ½ at f = fc.
  return std::sqrt(std::numbers::ln2 / 2.0) / (std::numbers::pi * cyclesPerPx);
}

std::vector<double> visibleDifference(const image::GrayView& a, const image::GrayView& b,
                                      const foveation::DisplayGeometry& display,
                                      glm::dvec2 gazePx) {
  const int w = a.width, h = a.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  std::vector<double> diff(n), sigma(n);
  double maxSigma = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      diff[i] = static_cast<double>(a.values[i]) - b.values[i];
      const glm::dvec2 p = pixelCentre(x, y);
      sigma[i] = visibilitySigmaPx(display.eccentricityDeg(p, gazePx), display.pixelsPerDegree(p));
      maxSigma = std::max(maxSigma, sigma[i]);
    }
  // Blur stack: level k has σ = k·step; a pixel mixes the two levels around
  // its σ. Cheaper than a per-pixel kernel and exact at the levels.
  const int levels = static_cast<int>(std::ceil(maxSigma / kSigmaStepPx)) + 1;
  std::vector<double> out(n, 0.0);
  std::vector<double> lower = diff;  // level 0: σ = 0
  for (int k = 1; k <= levels; ++k) {
    const std::vector<double> upper = image::gaussianBlur(diff, w, h, k * kSigmaStepPx);
    for (std::size_t i = 0; i < n; ++i) {
      const double t = sigma[i] / kSigmaStepPx - (k - 1);
      if (t < 0.0 || t > 1.0) continue;
      out[i] = (1.0 - t) * lower[i] + t * upper[i];
    }
    lower = upper;
  }
  return out;
}

core::Result<FoveatedErrors> foveatedErrors(const image::GrayView& a, const image::GrayView& b,
                                            const foveation::DisplayGeometry& display,
                                            glm::dvec2 gazePx, std::span<const float> whiteSpot) {
  if (auto same = image::checkSameSize(a, b); !same) return std::unexpected(same.error());
  if (display.renderPx != glm::ivec2(a.width, a.height))
    return core::fail("foveated metrics: the display renders ", display.renderPx.x, "x",
                      display.renderPx.y, " but the images are ", a.width, "x", a.height);
  const std::size_t n = a.values.size();
  if (!whiteSpot.empty() && whiteSpot.size() != n)
    return core::fail("foveated metrics: the white-spot mask holds ", whiteSpot.size(),
                      " values, expected ", n);
  FoveatedErrors e;
  if (!whiteSpot.empty()) {
    e.whiteSpotRmse = image::rmse(a, b, whiteSpot);
    e.whiteSpotMaxAbs = image::maxAbsoluteError(a, b, whiteSpot);
    e.whiteSpotPixels = static_cast<std::size_t>(
        std::count_if(whiteSpot.begin(), whiteSpot.end(), [](float v) { return v > 0.0f; }));
  }
  const auto eccentricity = eccentricityMapDeg(display, gazePx);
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
  const auto visible = visibleDifference(a, b, display, gazePx);
  double sum = 0.0;
  for (double v : visible) sum += v * v;
  e.visibleRmse = std::sqrt(sum / static_cast<double>(n));
  return e;
}

}  // namespace fovea::reference
