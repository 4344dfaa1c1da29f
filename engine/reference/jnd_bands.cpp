// The JND metric's frequency bands (jnd.hpp, steps 1–2): the mirror-padded
// transform, the raised-cosine band windows, the reference's local means and
// each test image's band contrasts.
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>

#include "engine/core/parallel.hpp"
#include "engine/reference/fft.hpp"
#include "engine/reference/jnd.hpp"

namespace fovea::reference {

// Images are padded by at least kPadPx (half on each side, by reflection)
// so the coarsest band's filter, some 128 px wide, sees mirrored content at
// the borders and not the opposite edge wrapped round.
constexpr std::size_t kPadPx = 256;

// Per spectrum entry (transposed layout) the frequency lies between band
// `first` and band first + 1: g_first = weight, g_first+1 = 1 − weight,
// every other band 0. The windows are cos² and sin² of (π/2)·log₂(f_b / f),
// so adjacent ones sum to 1.
struct JndBandPlan {
  glm::ivec2 size{0};
  std::size_t paddedW = 0, paddedH = 0;
  Fft2d fft;
  std::vector<std::uint8_t> first;
  std::vector<float> weight;

  explicit JndBandPlan(glm::ivec2 imageSize);

  // Band b's window at entry i.
  float band(std::size_t i, int b) const {
    if (first[i] == b) return weight[i];
    if (first[i] + 1 == b) return 1.0f - weight[i];
    return 0.0f;
  }
  // Σ_{j > b} g_j at entry i: everything coarser than band b (the local mean
  // under band b's contrast); the coarsest band divides by itself.
  float below(std::size_t i, int b) const {
    if (b == kJndBands - 1) return band(i, b);
    return (first[i] > b ? weight[i] : 0.0f) + (first[i] + 1 > b ? 1.0f - weight[i] : 0.0f);
  }
};

namespace {

// Index into [0, n) of i reflected at both ends (period 2n).
std::size_t reflect(std::ptrdiff_t i, std::size_t n) {
  const auto period = static_cast<std::ptrdiff_t>(2 * n);
  const std::ptrdiff_t m = ((i % period) + period) % period;
  return static_cast<std::size_t>(m < static_cast<std::ptrdiff_t>(n) ? m : period - 1 - m);
}

// Padded position → image position: the right (bottom) half of the padding
// mirrors the right edge, the other half the left edge it wraps round to.
std::size_t source(std::size_t padded, std::size_t n, std::size_t paddedN) {
  const std::size_t half = n + (paddedN - n) / 2;
  const auto p = static_cast<std::ptrdiff_t>(padded);
  return reflect(padded < half ? p : p - static_cast<std::ptrdiff_t>(paddedN), n);
}

// Signed frequency of DFT index k of length n, in cycles per pixel.
double frequency(std::size_t k, std::size_t n) {
  const auto kk = static_cast<double>(k), nn = static_cast<double>(n);
  return (k <= n / 2 ? kk : kk - nn) / nn;
}

std::vector<Complex> padded(const JndBandPlan& plan, std::span<const float> image) {
  const auto w = static_cast<std::size_t>(plan.size.x), h = static_cast<std::size_t>(plan.size.y);
  std::vector<Complex> out(plan.paddedW * plan.paddedH);
  core::parallelFor(plan.paddedH, core::hardwareThreads(), [&](std::size_t y) {
    const std::size_t sy = source(y, h, plan.paddedH);
    for (std::size_t x = 0; x < plan.paddedW; ++x)
      out[y * plan.paddedW + x] = image[sy * w + source(x, w, plan.paddedW)];
  });
  return out;
}

// One plan per image size, shared by every spectrum of that size (the bench
// uses one or two sizes; the tests a few).
std::shared_ptr<const JndBandPlan> planFor(glm::ivec2 size) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, std::shared_ptr<const JndBandPlan>> plans;
  const std::lock_guard lock(mutex);
  auto& plan = plans[{size.x, size.y}];
  if (!plan) plan = std::make_shared<const JndBandPlan>(size);
  return plan;
}

// Two real filterings of one real image's spectrum in one inverse transform:
// the windows are real and even, so spectrum·(wa + i·wb) comes back as
// filtered_a + i·filtered_b. Either output may be null (b past the last band).
// `minus` (may be empty) is subtracted from `spectrum` first: the transform
// is linear, so that is the spectrum of the difference image.
template <typename Window>
void filterPair(const JndBandPlan& plan, const std::vector<Complex>& spectrum,
                const std::vector<Complex>& minus, int a, int b, const Window& window,
                std::vector<float>* outA, std::vector<float>* outB) {
  std::vector<Complex> z(spectrum.size());
  core::parallelFor(plan.paddedW, core::hardwareThreads(), [&](std::size_t kx) {
    for (std::size_t ky = 0; ky < plan.paddedH; ++ky) {
      const std::size_t i = kx * plan.paddedH + ky;
      const float wa = window(i, a), wb = outB ? window(i, b) : 0.0f;
      const Complex s = minus.empty() ? spectrum[i] : spectrum[i] - minus[i];
      // s · (wa + i·wb), written out: std::complex's product checks for
      // infinities (C99 Annex G), several times slower.
      z[i] = Complex(s.real() * wa - s.imag() * wb, s.real() * wb + s.imag() * wa);
    }
  });
  plan.fft.inverse(z);
  const auto w = static_cast<std::size_t>(plan.size.x), h = static_cast<std::size_t>(plan.size.y);
  outA->resize(w * h);
  if (outB) outB->resize(w * h);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const Complex v = z[y * plan.paddedW + x];
      (*outA)[y * w + x] = v.real();
      if (outB) (*outB)[y * w + x] = v.imag();
    }
}

core::Result<void> checkLuminance(const image::GrayView& image, const char* what) {
  if (image.width <= 0 || image.height <= 0 ||
      image.values.size() != static_cast<std::size_t>(image.width) * image.height)
    return core::fail("JND: the ", what, " image is ", image.width, "x", image.height, " with ",
                      image.values.size(),
                      " values (expected a non-empty image, one value per pixel)");
  for (std::size_t i = 0; i < image.values.size(); ++i)
    if (!std::isfinite(image.values[i]) || image.values[i] < 0.0f)
      return core::fail("JND: the ", what, " image's pixel (", i % image.width, ", ",
                        i / image.width, ") is ", image.values[i],
                        " (expected a finite luminance ≥ 0 cd/m²)");
  return {};
}

}  // namespace

JndBandPlan::JndBandPlan(glm::ivec2 imageSize)
    : size(imageSize),
      paddedW(nextFftSize(static_cast<std::size_t>(imageSize.x) + kPadPx)),
      paddedH(nextFftSize(static_cast<std::size_t>(imageSize.y) + kPadPx)),
      fft(paddedW, paddedH) {
  first.resize(paddedW * paddedH);
  weight.resize(paddedW * paddedH);
  const double finest = jndBandCentreCyclesPerPx(0);
  core::parallelFor(paddedW, core::hardwareThreads(), [&](std::size_t kx) {
    const double fx = frequency(kx, paddedW);
    for (std::size_t ky = 0; ky < paddedH; ++ky) {
      const double fy = frequency(ky, paddedH);
      const double f = std::hypot(fx, fy);
      // t: octaves below the finest band's centre; band b is centred at t = b.
      const double t = f > 0.0 ? std::log2(finest / f) : kJndBands;
      const std::size_t i = kx * paddedH + ky;
      if (t <= 0.0) {
        first[i] = 0;
        weight[i] = 1.0f;
      } else if (t >= kJndBands - 1) {
        first[i] = kJndBands - 1;
        weight[i] = 1.0f;
      } else {
        const double b = std::floor(t);
        const double c = std::cos(0.5 * std::numbers::pi * (t - b));
        first[i] = static_cast<std::uint8_t>(b);
        weight[i] = static_cast<float>(c * c);
      }
    }
  });
}

double jndBandCentreCyclesPerPx(int band) { return 0.5 * std::exp2(-band); }

core::Result<JndSpectrum> JndSpectrum::make(const image::GrayView& luminance, const char* what) {
  if (auto ok = checkLuminance(luminance, what); !ok) return std::unexpected(ok.error());
  JndSpectrum out;
  out.size_ = {luminance.width, luminance.height};
  double sum = 0.0;
  for (float v : luminance.values) sum += v;
  out.meanCdM2_ = sum / static_cast<double>(luminance.values.size());
  out.plan_ = planFor(out.size_);
  out.spectrum_ = padded(*out.plan_, luminance.values);
  out.plan_->fft.forward(out.spectrum_);
  return out;
}

core::Result<JndReference> JndReference::make(const image::GrayView& luminance,
                                              const JndSettings& settings) {
  auto spectrum = JndSpectrum::make(luminance, "reference");
  if (!spectrum) return std::unexpected(spectrum.error());
  JndReference r;
  r.spectrum_ = std::move(*spectrum);
  const JndBandPlan& plan = *r.spectrum_.plan_;
  const auto below = [&](std::size_t i, int b) { return plan.below(i, b); };
  // Bands 5 and 6 divide by the same low-pass (everything below band 5).
  for (int b = 0; b + 1 < kJndBands - 1; b += 2)
    filterPair(plan, r.spectrum_.spectrum_, {}, b, b + 1, below, &r.localMean_[b],
               &r.localMean_[b + 1]);
  r.localMean_[kJndBands - 1] = r.localMean_[kJndBands - 2];
  const auto floor = static_cast<float>(settings.blackCdM2);
  for (auto& mean : r.localMean_)
    for (float& v : mean) v = std::max(v, floor);
  return r;
}

core::Result<BandContrasts> bandContrasts(const JndSpectrum& test, const JndReference& reference) {
  if (test.size() != reference.size())
    return core::fail("JND: the test image is ", test.size().x, "x", test.size().y,
                      " but the reference is ", reference.size().x, "x", reference.size().y);
  const JndBandPlan& plan = *test.plan_;
  BandContrasts out;
  out.size = test.size();
  const auto band = [&](std::size_t i, int b) { return plan.band(i, b); };
  for (int b = 0; b < kJndBands; b += 2)
    filterPair(plan, test.spectrum_, reference.spectrum_.spectrum_, b, b + 1, band,
               &out.contrast[b], b + 1 < kJndBands ? &out.contrast[b + 1] : nullptr);
  for (int b = 0; b < kJndBands; ++b) {
    const auto mean = reference.localMean(b);
    auto& c = out.contrast[b];
    for (std::size_t i = 0; i < c.size(); ++i) c[i] = std::abs(c[i]) / mean[i];
  }
  return out;
}

core::Result<BandContrasts> bandContrasts(const image::GrayView& test,
                                          const JndReference& reference) {
  auto spectrum = JndSpectrum::make(test, "test");
  if (!spectrum) return std::unexpected(spectrum.error());
  return bandContrasts(*spectrum, reference);
}

}  // namespace fovea::reference
