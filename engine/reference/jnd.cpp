// The JND metric's viewer, map and summary (jnd.hpp, steps 3–4); the bands
// are in jnd_bands.cpp.
#include "engine/reference/jnd.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/core/parallel.hpp"
#include "engine/reference/contrast_sensitivity.hpp"

namespace fovea::reference {
namespace {

core::Result<void> checkSettings(const JndSettings& s) {
  if (!std::isfinite(s.k) || s.k < 0.0)
    return core::fail("JND: k is ", s.k, " (expected a finite value ≥ 0; the paper's 0.030–0.057)");
  if (!std::isfinite(s.bandBeta) || s.bandBeta < 1.0 || !std::isfinite(s.pixelBeta) ||
      s.pixelBeta < 1.0)
    return core::fail("JND: the Minkowski exponents are ", s.bandBeta, " and ", s.pixelBeta,
                      " (expected finite values ≥ 1)");
  if (!std::isfinite(s.blackCdM2) || s.blackCdM2 <= 0.0)
    return core::fail("JND: the black level is ", s.blackCdM2, " cd/m² (expected > 0)");
  return {};
}

// x^β, with the common β = 4 as two squarings (pow is the map's hot spot).
double power(double x, double beta) {
  if (beta == 4.0) {
    const double s = x * x;
    return s * s;
  }
  return std::pow(x, beta);
}

double root(double x, double beta) {
  return beta == 4.0 ? std::sqrt(std::sqrt(x)) : std::pow(x, 1.0 / beta);
}

JndStats statsOf(std::vector<float> values, double beta) {
  JndStats s;
  s.pixels = values.size();
  if (values.empty()) return s;
  double sum = 0.0, sumPower = 0.0;
  std::size_t above = 0;
  for (float v : values) {
    sum += v;
    sumPower += power(v, beta);
    above += v > 1.0f ? 1 : 0;
  }
  const auto n = static_cast<double>(values.size());
  s.mean = sum / n;
  s.pooled = root(sumPower / n, beta);
  s.shareAbove1 = static_cast<double>(above) / n;
  // Nearest rank: the smallest value with at least 99 % of values ≤ it.
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * n)) - 1;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(rank),
                   values.end());
  s.p99 = values[rank];
  s.max = *std::max_element(values.begin() + static_cast<std::ptrdiff_t>(rank), values.end());
  return s;
}

}  // namespace

core::Result<JndViewer> JndViewer::make(const foveation::DisplayGeometry& display,
                                        glm::dvec2 gazePx, double adaptingCdM2,
                                        const JndSettings& settings) {
  if (auto ok = checkSettings(settings); !ok) return std::unexpected(ok.error());
  if (!std::isfinite(adaptingCdM2) || adaptingCdM2 <= 0.0)
    return core::fail("JND: the adapting luminance is ", adaptingCdM2, " cd/m² (expected > 0)");
  if (!std::isfinite(gazePx.x) || !std::isfinite(gazePx.y))
    return core::fail("JND: the gaze (", gazePx.x, ", ", gazePx.y, ") is not a finite position");
  JndViewer v;
  v.size_ = display.renderPx;
  v.settings_ = settings;
  const auto w = static_cast<std::size_t>(v.size_.x), h = static_cast<std::size_t>(v.size_.y);
  v.eccentricityDeg_.resize(w * h);
  for (auto& s : v.sensitivity_) s.resize(w * h);
  // Barten's field size: the display's horizontal extent as seen.
  const double fieldDeg =
      2.0 * std::atan(0.5 * display.widthCm / display.viewingDistanceCm) * 180.0 / std::numbers::pi;
  core::parallelFor(h, core::hardwareThreads(), [&](std::size_t y) {
    for (std::size_t x = 0; x < w; ++x) {
      const glm::dvec2 centre(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5);
      const std::size_t i = y * w + x;
      const double e = display.eccentricityDeg(centre, gazePx);
      const double ppd = display.pixelsPerDegree(centre);
      v.eccentricityDeg_[i] = e;
      for (int b = 0; b < kJndBands; ++b) {
        const double cpd = jndBandCentreCyclesPerPx(b) * ppd;
        v.sensitivity_[b][i] =
            static_cast<float>(1.0 / contrastThreshold(e, cpd, settings.k, adaptingCdM2, fieldDeg));
      }
    }
  });
  return v;
}

core::Result<std::vector<float>> jndMap(const BandContrasts& contrasts, const JndViewer& viewer) {
  if (contrasts.size != viewer.size())
    return core::fail("JND: the images are ", contrasts.size.x, "x", contrasts.size.y,
                      " but the viewer's display renders ", viewer.size().x, "x", viewer.size().y);
  const std::size_t n = contrasts.contrast[0].size();
  const double beta = viewer.settings().bandBeta;
  std::vector<float> map(n);
  constexpr std::size_t kChunk = 4096;
  core::parallelFor((n + kChunk - 1) / kChunk, core::hardwareThreads(), [&](std::size_t chunk) {
    const std::size_t end = std::min(n, (chunk + 1) * kChunk);
    for (std::size_t i = chunk * kChunk; i < end; ++i) {
      double sum = 0.0;
      for (int b = 0; b < kJndBands; ++b)
        sum +=
            power(static_cast<double>(contrasts.contrast[b][i]) * viewer.sensitivity(b)[i], beta);
      map[i] = static_cast<float>(root(sum, beta));
    }
  });
  return map;
}

JndSummary summarizeJnd(std::span<const float> map, std::span<const double> eccentricityDeg,
                        double pixelBeta) {
  JndSummary out;
  out.all = statsOf({map.begin(), map.end()}, pixelBeta);
  std::array<std::vector<float>, kJndEccentricityBands> byBand;
  for (std::size_t i = 0; i < map.size() && i < eccentricityDeg.size(); ++i) {
    const auto upper =
        std::upper_bound(kBandEdgesDeg.begin(), kBandEdgesDeg.end(), eccentricityDeg[i]);
    byBand[static_cast<std::size_t>(upper - kBandEdgesDeg.begin()) - 1].push_back(map[i]);
  }
  for (std::size_t b = 0; b < kJndEccentricityBands; ++b)
    out.byEccentricity[b] = statsOf(std::move(byBand[b]), pixelBeta);
  return out;
}

core::Result<JndResult> jnd(const image::GrayView& test, const image::GrayView& reference,
                            const foveation::DisplayGeometry& display, glm::dvec2 gazePx,
                            const JndSettings& settings) {
  auto ref = JndReference::make(reference, settings);
  if (!ref) return std::unexpected(ref.error());
  auto contrasts = bandContrasts(test, *ref);
  if (!contrasts) return std::unexpected(contrasts.error());
  auto viewer = JndViewer::make(display, gazePx, ref->meanCdM2(), settings);
  if (!viewer) return std::unexpected(viewer.error());
  auto map = jndMap(*contrasts, *viewer);
  if (!map) return std::unexpected(map.error());
  JndResult result;
  result.summary = summarizeJnd(*map, viewer->eccentricityDeg(), settings.pixelBeta);
  result.map = std::move(*map);
  return result;
}

}  // namespace fovea::reference
