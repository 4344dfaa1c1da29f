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

// Images are padded to twice their size by reflection (the even extension:
// I, then I mirrored), so the transform's periodic image is continuous
// everywhere and every filter sees reflecting borders. A shorter pad joins
// the two mirrored edges somewhere in the padding, and where the image's
// left and right edges differ that join is a false edge the coarse bands
// carry back into the picture. 2·n is a valid size for every size the
// project uses (1280, 720, 1920, 1080, … double to 2ᵃ3ᵇ5ᶜ); where it is not,
// the next valid size keeps the join half a width away.
std::size_t paddedSize(int n) { return nextFftSize(2 * static_cast<std::size_t>(n)); }

// The local mean's floor as a share of the reference's luminance under the
// coarsest band's Gaussian (σ ≈ 62 px, some 2° at 720p): the veil that the
// eye's straylight lays over every point from its surround (docs/metrics.md,
// "Limits": a round figure for a young eye, a modelling choice).
constexpr double kGlareShare = 0.1;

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
  std::vector<float> frequencySq;  // |f|², cycles per pixel squared

  explicit JndBandPlan(glm::ivec2 imageSize);

  // Band b's window at entry i.
  float band(std::size_t i, int b) const {
    if (first[i] == b) return weight[i];
    if (first[i] + 1 == b) return 1.0f - weight[i];
    return 0.0f;
  }
  // The local mean under band b's contrast: a Gaussian low-pass whose gain
  // at the band's centre is 1 %, σ_b = √(ln 100 / 2π²) / f_b. A Gaussian
  // because its kernel is positive: a sharp spectral low-pass rings below 0
  // on the dark side of an edge, and a contrast divided by that is
  // meaningless (thousands of JND at black pixels beside bright ones).
  float mean(std::size_t i, int b) const {
    const double fb = jndBandCentreCyclesPerPx(b);
    const double sigmaSq =
        std::log(100.0) / (2.0 * std::numbers::pi * std::numbers::pi) / (fb * fb);
    return static_cast<float>(
        std::exp(-2.0 * std::numbers::pi * std::numbers::pi * sigmaSq * frequencySq[i]));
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
      paddedW(paddedSize(imageSize.x)),
      paddedH(paddedSize(imageSize.y)),
      fft(paddedW, paddedH) {
  first.resize(paddedW * paddedH);
  weight.resize(paddedW * paddedH);
  frequencySq.resize(paddedW * paddedH);
  const double finest = jndBandCentreCyclesPerPx(0);
  core::parallelFor(paddedW, core::hardwareThreads(), [&](std::size_t kx) {
    const double fx = frequency(kx, paddedW);
    for (std::size_t ky = 0; ky < paddedH; ++ky) {
      const double fy = frequency(ky, paddedH);
      const double f = std::hypot(fx, fy);
      frequencySq[kx * paddedH + ky] = static_cast<float>(fx * fx + fy * fy);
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
  const auto gaussian = [&](std::size_t i, int b) { return plan.mean(i, b); };
  for (int b = 0; b < kJndBands; b += 2)
    filterPair(plan, r.spectrum_.spectrum_, {}, b, b + 1, gaussian, &r.localMean_[b],
               b + 1 < kJndBands ? &r.localMean_[b + 1] : nullptr);
  // Veiling glare: the eye's straylight spreads the surround's light over
  // every point of the retinal image, so no local mean is darker than a
  // share of its surround's (kGlareShare), nor than the panel's black.
  const std::vector<float> surround = r.localMean_[kJndBands - 1];
  const auto black = static_cast<float>(settings.blackCdM2);
  const auto glare = static_cast<float>(kGlareShare);
  for (auto& localMean : r.localMean_)
    for (std::size_t i = 0; i < localMean.size(); ++i)
      localMean[i] = std::max({localMean[i], black, glare * surround[i]});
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

core::Result<BandContrasts> signedBandContrasts(const JndSpectrum& image,
                                                const JndReference& reference) {
  if (image.size() != reference.size())
    return core::fail("JND: the image is ", image.size().x, "x", image.size().y,
                      " but the reference is ", reference.size().x, "x", reference.size().y);
  const JndBandPlan& plan = *image.plan_;
  BandContrasts out;
  out.size = image.size();
  const auto band = [&](std::size_t i, int b) { return plan.band(i, b); };
  for (int b = 0; b < kJndBands; b += 2)
    filterPair(plan, image.spectrum_, {}, b, b + 1, band, &out.contrast[b],
               b + 1 < kJndBands ? &out.contrast[b + 1] : nullptr);
  for (int b = 0; b < kJndBands; ++b) {
    const auto mean = reference.localMean(b);
    auto& c = out.contrast[b];
    for (std::size_t i = 0; i < c.size(); ++i) c[i] /= mean[i];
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
