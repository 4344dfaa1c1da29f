// Contrast masking (jnd_masking.hpp): local band amplitudes, mutual
// maskers, the threshold elevation and the masked band JND.
#include "engine/reference/jnd_masking.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/parallel.hpp"

namespace fovea::reference {
namespace {

// Index into [0, n) of i reflected at both ends (period 2n), as the bands'
// padding reflects.
std::ptrdiff_t reflect(std::ptrdiff_t i, std::ptrdiff_t n) {
  const std::ptrdiff_t period = 2 * n;
  const std::ptrdiff_t m = ((i % period) + period) % period;
  return m < n ? m : period - 1 - m;
}

// One pass of the mean over one band period λ = 2h along `count` lines of
// `length` values `stride` apart: weights ½, 1, …, 1, ½ over 2h + 1 values,
// so its response is a box of width λ times cos(π f): 0 at every multiple
// of 1/λ, the ripple of C_b² at a band-centre grating included.
void periodMean(std::vector<float>& values, std::size_t length, std::size_t count,
                std::size_t lineStep, std::size_t stride, std::ptrdiff_t h) {
  const auto n = static_cast<std::ptrdiff_t>(length);
  core::parallelFor(count, core::hardwareThreads(), [&](std::size_t line) {
    const std::size_t base = line * lineStep;
    std::vector<double> prefix(static_cast<std::size_t>(n + 2 * h + 1), 0.0);
    std::vector<float> source(length);
    for (std::size_t i = 0; i < length; ++i) source[i] = values[base + i * stride];
    for (std::ptrdiff_t j = 0; j < n + 2 * h; ++j)
      prefix[static_cast<std::size_t>(j + 1)] =
          prefix[static_cast<std::size_t>(j)] + source[static_cast<std::size_t>(reflect(j - h, n))];
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const double sum =
          prefix[static_cast<std::size_t>(i + 2 * h + 1)] - prefix[static_cast<std::size_t>(i)];
      const double ends = source[static_cast<std::size_t>(reflect(i - h, n))] +
                          source[static_cast<std::size_t>(reflect(i + h, n))];
      values[base + static_cast<std::size_t>(i) * stride] =
          static_cast<float>((sum - 0.5 * ends) / static_cast<double>(2 * h));
    }
  });
}

}  // namespace

BandMaskers bandAmplitudes(const BandContrasts& signedContrasts) {
  BandMaskers out;
  out.size = signedContrasts.size;
  const auto w = static_cast<std::size_t>(out.size.x), h = static_cast<std::size_t>(out.size.y);
  for (int b = 0; b < kJndBands; ++b) {
    auto& a = out.amplitude[b];
    if (b == kJndBands - 1) {  // the coarsest band holds the mean: no masker
      a.assign(w * h, 0.0f);
      continue;
    }
    const auto& c = signedContrasts.contrast[b];
    a.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) a[i] = c[i] * c[i];
    // Band b's period is 2^(b+1) px; twice along each axis (a smooth kernel).
    const std::ptrdiff_t half = std::ptrdiff_t{1} << b;
    for (int pass = 0; pass < 2; ++pass) {
      periodMean(a, w, h, w, 1, half);  // rows
      periodMean(a, h, w, 1, w, half);  // columns
    }
    for (auto& v : a) v = std::sqrt(2.0f * std::max(v, 0.0f));
  }
  return out;
}

core::Result<BandMaskers> mutualMaskers(const BandMaskers& test, const BandMaskers& reference) {
  if (test.size != reference.size)
    return core::fail("masking: the test maskers are ", test.size.x, "x", test.size.y,
                      " but the reference's are ", reference.size.x, "x", reference.size.y);
  BandMaskers out;
  out.size = test.size;
  for (int b = 0; b < kJndBands; ++b) {
    out.amplitude[b].resize(test.amplitude[b].size());
    for (std::size_t i = 0; i < out.amplitude[b].size(); ++i)
      out.amplitude[b][i] = std::min(test.amplitude[b][i], reference.amplitude[b][i]);
  }
  return out;
}

double thresholdElevation(double maskerThresholds, const MaskingSettings& s) {
  return std::pow(1.0 + std::pow(s.k * maskerThresholds, s.q), 1.0 / s.p);
}

core::Result<BandContrasts> maskedBandJnd(const BandContrasts& contrasts,
                                          const BandMaskers& maskers, const JndViewer& viewer,
                                          const MaskingSettings& settings) {
  if (contrasts.size != viewer.size() || maskers.size != viewer.size())
    return core::fail("masking: the contrasts are ", contrasts.size.x, "x", contrasts.size.y,
                      ", the maskers ", maskers.size.x, "x", maskers.size.y,
                      " and the viewer's display renders ", viewer.size().x, "x", viewer.size().y,
                      " (expected one size)");
  if (!(settings.p > 0.0) || !(settings.q > 0.0) || !(settings.k >= 0.0) ||
      !std::isfinite(settings.p) || !std::isfinite(settings.q) || !std::isfinite(settings.k))
    return core::fail("masking: p = ", settings.p, ", q = ", settings.q, ", k = ", settings.k,
                      " (expected finite p, q > 0 and k ≥ 0)");
  BandContrasts out;
  out.size = contrasts.size;
  for (int b = 0; b < kJndBands; ++b) {
    const auto& c = contrasts.contrast[b];
    const auto& m = maskers.amplitude[b];
    const auto s = viewer.sensitivity(b);
    auto& d = out.contrast[b];
    d.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      const double sensitivity = s[i];
      d[i] = static_cast<float>(static_cast<double>(c[i]) * sensitivity /
                                thresholdElevation(m[i] * sensitivity, settings));
    }
  }
  return out;
}

std::vector<float> poolBands(const BandContrasts& bandJnd, double bandBeta) {
  const std::size_t n = bandJnd.contrast[0].size();
  std::vector<float> map(n);
  for (std::size_t i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int b = 0; b < kJndBands; ++b) sum += std::pow(bandJnd.contrast[b][i], bandBeta);
    map[i] = static_cast<float>(std::pow(sum, 1.0 / bandBeta));
  }
  return map;
}

}  // namespace fovea::reference
