// The mixed-radix FFT against the DFT's definition, summed directly in double.
#include "engine/reference/fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fovea::reference {
namespace {

std::vector<std::complex<double>> directDft(const std::vector<Complex>& x, bool inverse) {
  const std::size_t n = x.size();
  std::vector<std::complex<double>> out(n);
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < n; ++j) {
      const double angle = (inverse ? 2.0 : -2.0) * std::numbers::pi *
                           static_cast<double>((j * k) % n) / static_cast<double>(n);
      out[k] += std::complex<double>(x[j]) * std::polar(1.0, angle);
    }
  return out;
}

std::vector<Complex> randomSignal(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<Complex> x(n);
  for (auto& v : x) v = {u(rng), u(rng)};
  return x;
}

TEST(Fft, MatchesTheDirectSumForEveryRadixMix) {
  for (std::size_t n :
       {1u, 2u, 3u, 4u, 5u, 6u, 8u, 9u, 12u, 15u, 16u, 25u, 30u, 60u, 100u, 128u, 243u, 1000u}) {
    for (bool inverse : {false, true}) {
      const auto x = randomSignal(n, static_cast<unsigned>(n));
      const auto expected = directDft(x, inverse);
      auto y = x;
      std::vector<Complex> scratch(n);
      Fft1d(n).transform(y.data(), scratch.data(), inverse);
      double worst = 0.0;
      for (std::size_t k = 0; k < n; ++k)
        worst = std::max(worst, std::abs(std::complex<double>(y[k]) - expected[k]));
      // Float rounding grows like √n·log n; the sums' magnitude is about √n.
      EXPECT_LT(worst, 2e-5 * std::sqrt(static_cast<double>(n)) * (1.0 + std::log2(n)))
          << "n = " << n << (inverse ? " inverse" : " forward");
    }
  }
}

TEST(Fft, SizesWithPrimesAboveFiveAreRefusedAndRoundedUp) {
  EXPECT_THROW(Fft1d(7), std::invalid_argument);
  EXPECT_THROW(Fft1d(0), std::invalid_argument);
  EXPECT_EQ(nextFftSize(0), 1u);
  EXPECT_EQ(nextFftSize(7), 8u);
  EXPECT_EQ(nextFftSize(1280 + 256), 1536u);  // 2⁹·3
  EXPECT_EQ(nextFftSize(720 + 256), 1000u);   // 2³·5³
  EXPECT_EQ(nextFftSize(1081), 1125u);        // 3²·5³
}

TEST(Fft2d, APlaneWaveLandsInItsTransposedBinAndComesBack) {
  const std::size_t w = 24, h = 10, kx = 5, ky = 3;
  std::vector<Complex> image(w * h);
  for (std::size_t y = 0; y < h; ++y)
    for (std::size_t x = 0; x < w; ++x) {
      const double phase = 2.0 * std::numbers::pi *
                           (static_cast<double>(kx * x) / w + static_cast<double>(ky * y) / h);
      image[y * w + x] = std::polar(1.0f, static_cast<float>(phase));
    }
  const auto original = image;
  const Fft2d fft(w, h);
  fft.forward(image);
  for (std::size_t fx = 0; fx < w; ++fx)
    for (std::size_t fy = 0; fy < h; ++fy) {
      const double expected = fx == kx && fy == ky ? static_cast<double>(w * h) : 0.0;
      EXPECT_NEAR(std::abs(image[fx * h + fy]), expected, 1e-3) << fx << ", " << fy;
    }
  fft.inverse(image);
  for (std::size_t i = 0; i < image.size(); ++i)
    EXPECT_LT(std::abs(image[i] - original[i]), 1e-5f) << i;
}

}  // namespace
}  // namespace fovea::reference
