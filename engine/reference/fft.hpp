#pragma once
// A complex fast Fourier transform for the JND metric's frequency bands
// (jnd.hpp): mixed radix 2, 3, 4 and 5, Stockham ordering (no bit reversal;
// each stage reads one buffer and writes the other). Sizes must have no prime
// factor above 5; nextFftSize gives the smallest such size ≥ n, so an image
// padded to it wastes at most a few per cent (1280 + 256 → 1536 = 2⁹·3).
#include <complex>
#include <cstddef>
#include <vector>

namespace fovea::reference {

using Complex = std::complex<float>;

// The smallest n' ≥ max(n, 1) whose prime factors are 2, 3 and 5.
std::size_t nextFftSize(std::size_t n);

// One length's plan: its radices and twiddle factors, computed once.
class Fft1d {
 public:
  // `size` ≥ 1 with no prime factor above 5 (checked: throws
  // std::invalid_argument otherwise, a programming error).
  explicit Fft1d(std::size_t size);

  std::size_t size() const { return size_; }
  // In place; `scratch` holds size() values. Forward: X_k = Σ x_j e^(−2πi jk/n).
  // Inverse: the conjugate sum, unscaled (the caller divides by n).
  void transform(Complex* data, Complex* scratch, bool inverse) const;

 private:
  struct Stage {
    int radix = 0;
    std::size_t offset = 0;  // into twiddles_: m·radix values, W_n^(j·t)
  };
  std::size_t size_;
  std::vector<Stage> stages_;
  std::vector<std::complex<float>> twiddles_;
};

// A width × height complex image, rows contiguous. The spectrum is kept
// transposed (index kx·height + ky), which saves one transpose each way;
// inverse() takes that layout back to the image's and divides by w·h.
class Fft2d {
 public:
  Fft2d(std::size_t width, std::size_t height);

  std::size_t width() const { return rows_.size(); }
  std::size_t height() const { return columns_.size(); }

  void forward(std::vector<Complex>& image) const;     // image → transposed spectrum
  void inverse(std::vector<Complex>& spectrum) const;  // transposed spectrum → image

 private:
  Fft1d rows_, columns_;
};

}  // namespace fovea::reference
