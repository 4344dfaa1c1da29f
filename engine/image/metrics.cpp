#include "engine/image/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fovea::image {
namespace {

// Weighted sums in double: AO maps at 4K hold 8 M pixels, and float
// accumulation would lose the small differences being measured.
template <typename PerPixel>
double weightedMean(const GrayView& a, const GrayView& b, std::span<const float> mask,
                    PerPixel perPixel) {
  const std::size_t n = std::min(a.values.size(), b.values.size());
  double sum = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = mask.empty() ? 1.0 : (i < mask.size() ? mask[i] : 0.0);
    if (!(w > 0.0)) continue;
    sum += w * perPixel(static_cast<double>(a.values[i]) - static_cast<double>(b.values[i]));
    weight += w;
  }
  return weight > 0.0 ? sum / weight : 0.0;
}

// Separable Gaussian filter of one image, window truncated at the border and
// renormalised by the weights that fall inside.
std::vector<double> gaussianFilter(std::span<const double> in, int width, int height,
                                   std::span<const double> taps) {
  const int radius = static_cast<int>(taps.size() / 2);
  std::vector<double> rows(in.size()), out(in.size());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double sum = 0.0, weight = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        const int xx = x + k;
        if (xx < 0 || xx >= width) continue;
        const double w = taps[static_cast<std::size_t>(k + radius)];
        sum += w * in[static_cast<std::size_t>(y) * width + xx];
        weight += w;
      }
      rows[static_cast<std::size_t>(y) * width + x] = sum / weight;
    }
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double sum = 0.0, weight = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        const int yy = y + k;
        if (yy < 0 || yy >= height) continue;
        const double w = taps[static_cast<std::size_t>(k + radius)];
        sum += w * rows[static_cast<std::size_t>(yy) * width + x];
        weight += w;
      }
      out[static_cast<std::size_t>(y) * width + x] = sum / weight;
    }
  return out;
}

}  // namespace

core::Result<void> checkSameSize(const GrayView& a, const GrayView& b) {
  auto holds = [](const GrayView& v) {
    return v.width > 0 && v.height > 0 &&
           v.values.size() == static_cast<std::size_t>(v.width) * v.height;
  };
  if (!holds(a) || !holds(b))
    return core::fail("metrics: an image is empty or does not hold width × height values");
  if (a.width != b.width || a.height != b.height)
    return core::fail("metrics: images differ in size (", a.width, "x", a.height, " and ", b.width,
                      "x", b.height, ")");
  return {};
}

double rmse(const GrayView& a, const GrayView& b, std::span<const float> mask) {
  return std::sqrt(weightedMean(a, b, mask, [](double d) { return d * d; }));
}

double meanAbsoluteError(const GrayView& a, const GrayView& b, std::span<const float> mask) {
  return weightedMean(a, b, mask, [](double d) { return std::abs(d); });
}

double maxAbsoluteError(const GrayView& a, const GrayView& b, std::span<const float> mask) {
  const std::size_t n = std::min(a.values.size(), b.values.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!mask.empty() && !(i < mask.size() && mask[i] > 0.0f)) continue;
    worst = std::max(worst, std::abs(static_cast<double>(a.values[i]) - b.values[i]));
  }
  return worst;
}

double psnrFromRmse(double rmseValue, double peak) {
  if (rmseValue <= 0.0) return std::numeric_limits<double>::infinity();
  return 20.0 * std::log10(peak / rmseValue);
}

std::vector<double> ssimMap(const GrayView& a, const GrayView& b) {
  constexpr double sigma = 1.5, peak = 1.0;
  constexpr double c1 = (0.01 * peak) * (0.01 * peak);
  constexpr double c2 = (0.03 * peak) * (0.03 * peak);
  std::vector<double> taps(11);
  for (int k = -5; k <= 5; ++k)
    taps[static_cast<std::size_t>(k + 5)] = std::exp(-0.5 * k * k / (sigma * sigma));

  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  std::vector<double> x(n), y(n), xx(n), yy(n), xy(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = a.values[i];
    y[i] = b.values[i];
    xx[i] = x[i] * x[i];
    yy[i] = y[i] * y[i];
    xy[i] = x[i] * y[i];
  }
  const auto mx = gaussianFilter(x, a.width, a.height, taps);
  const auto my = gaussianFilter(y, a.width, a.height, taps);
  const auto mxx = gaussianFilter(xx, a.width, a.height, taps);
  const auto myy = gaussianFilter(yy, a.width, a.height, taps);
  const auto mxy = gaussianFilter(xy, a.width, a.height, taps);
  std::vector<double> map(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = mxx[i] - mx[i] * mx[i];
    const double vy = myy[i] - my[i] * my[i];
    const double cov = mxy[i] - mx[i] * my[i];
    map[i] = ((2.0 * mx[i] * my[i] + c1) * (2.0 * cov + c2)) /
             ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
  }
  return map;
}

double ssim(const GrayView& a, const GrayView& b) {
  const auto map = ssimMap(a, b);
  double sum = 0.0;
  for (double v : map) sum += v;
  return map.empty() ? 1.0 : sum / static_cast<double>(map.size());
}

std::vector<double> gaussianBlur(std::span<const double> values, int width, int height,
                                 double sigmaPx) {
  if (!(sigmaPx > 0.0)) return {values.begin(), values.end()};
  const int radius = static_cast<int>(std::ceil(3.0 * sigmaPx));
  std::vector<double> taps(static_cast<std::size_t>(2 * radius + 1));
  for (int k = -radius; k <= radius; ++k)
    taps[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * k * k / (sigmaPx * sigmaPx));
  return gaussianFilter(values, width, height, taps);
}

core::Result<ErrorMeasures> compare(const GrayView& a, const GrayView& b) {
  if (auto same = checkSameSize(a, b); !same) return std::unexpected(same.error());
  ErrorMeasures m;
  m.rmse = rmse(a, b);
  m.mae = meanAbsoluteError(a, b);
  m.maxAbs = maxAbsoluteError(a, b);
  m.psnrDb = psnrFromRmse(m.rmse);
  m.ssim = ssim(a, b);
  return m;
}

}  // namespace fovea::image
