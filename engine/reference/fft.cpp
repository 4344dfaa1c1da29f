#include "engine/reference/fft.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>

#include "engine/core/parallel.hpp"

namespace fovea::reference {
namespace {

bool smooth(std::size_t n) {
  for (std::size_t p : {2u, 3u, 5u})
    while (n % p == 0) n /= p;
  return n == 1;
}

// a·b written out: std::complex's operator* checks for infinities (C99
// Annex G), which makes it several times slower.
inline Complex mul(Complex a, Complex b) {
  return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// e^(−2πi·k/n) in double, stored as float.
Complex root(std::size_t k, std::size_t n) {
  const double angle = -2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
  return {static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle))};
}

// One Stockham stage of radix p on a sub-length n = m·p with stride s: the
// p inputs x[q + s(j + r·m)] of each (j, q) go through a p-point DFT, then
// output t is turned by W_n^(j·t) and lands at y[q + s(p·j + t)].
template <int p>
void stage(const Complex* x, Complex* y, std::size_t m, std::size_t s, const Complex* twiddle,
           bool inverse) {
  // The p-point DFT's own roots: W_p^k.
  Complex w[p];
  for (int k = 0; k < p; ++k) {
    w[k] = root(static_cast<std::size_t>(k), p);
    if (inverse) w[k] = std::conj(w[k]);
  }
  for (std::size_t j = 0; j < m; ++j) {
    Complex turn[p];
    for (int t = 0; t < p; ++t)
      turn[t] = inverse ? std::conj(twiddle[j * p + t]) : twiddle[j * p + t];
    for (std::size_t q = 0; q < s; ++q) {
      Complex a[p];
      for (int r = 0; r < p; ++r) a[r] = x[q + s * (j + r * m)];
      Complex b[p];
      if constexpr (p == 2) {
        b[0] = a[0] + a[1];
        b[1] = a[0] - a[1];
      } else if constexpr (p == 4) {
        // W_4 = ∓i: multiplications by i are swaps.
        const Complex s02 = a[0] + a[2], d02 = a[0] - a[2];
        const Complex s13 = a[1] + a[3], d13 = a[1] - a[3];
        const Complex rot = inverse ? Complex(-d13.imag(), d13.real())
                                    : Complex(d13.imag(), -d13.real());  // d13 · W_4
        b[0] = s02 + s13;
        b[1] = d02 + rot;
        b[2] = s02 - s13;
        b[3] = d02 - rot;
      } else {
        for (int t = 0; t < p; ++t) {
          Complex sum = a[0];
          for (int r = 1; r < p; ++r) sum += mul(a[r], w[(r * t) % p]);
          b[t] = sum;
        }
      }
      for (int t = 0; t < p; ++t) y[q + s * (p * j + t)] = mul(b[t], turn[t]);
    }
  }
}

// rows × cols → cols × rows, in 32 × 32 blocks so both sides stay in cache.
void transpose(const std::vector<Complex>& in, std::vector<Complex>& out, std::size_t rows,
               std::size_t cols) {
  constexpr std::size_t kBlock = 32;
  const std::size_t blocks = (rows + kBlock - 1) / kBlock;
  core::parallelFor(blocks, core::hardwareThreads(), [&](std::size_t b) {
    const std::size_t r0 = b * kBlock, r1 = std::min(rows, r0 + kBlock);
    for (std::size_t c0 = 0; c0 < cols; c0 += kBlock) {
      const std::size_t c1 = std::min(cols, c0 + kBlock);
      for (std::size_t r = r0; r < r1; ++r)
        for (std::size_t c = c0; c < c1; ++c) out[c * rows + r] = in[r * cols + c];
    }
  });
}

// Every row of a rows × length image through `fft`, on all cores.
void transformRows(const Fft1d& fft, std::vector<Complex>& image, std::size_t rows, bool inverse) {
  const std::size_t length = fft.size();
  constexpr std::size_t kRowsPerTask = 8;
  const std::size_t tasks = (rows + kRowsPerTask - 1) / kRowsPerTask;
  core::parallelFor(tasks, core::hardwareThreads(), [&](std::size_t task) {
    std::vector<Complex> scratch(length);
    const std::size_t end = std::min(rows, (task + 1) * kRowsPerTask);
    for (std::size_t r = task * kRowsPerTask; r < end; ++r)
      fft.transform(image.data() + r * length, scratch.data(), inverse);
  });
}

}  // namespace

std::size_t nextFftSize(std::size_t n) {
  n = std::max<std::size_t>(n, 1);
  while (!smooth(n)) ++n;
  return n;
}

Fft1d::Fft1d(std::size_t size) : size_(size) {
  if (size == 0 || !smooth(size))
    throw std::invalid_argument("Fft1d: the size must be > 0 with no prime factor above 5");
  std::size_t n = size;
  while (n > 1) {
    const int radix = n % 4 == 0 ? 4 : n % 2 == 0 ? 2 : n % 3 == 0 ? 3 : 5;
    const std::size_t m = n / static_cast<std::size_t>(radix);
    stages_.push_back({radix, twiddles_.size()});
    for (std::size_t j = 0; j < m; ++j)
      for (int t = 0; t < radix; ++t) twiddles_.push_back(root(j * static_cast<std::size_t>(t), n));
    n = m;
  }
}

void Fft1d::transform(Complex* data, Complex* scratch, bool inverse) const {
  Complex* x = data;
  Complex* y = scratch;
  std::size_t n = size_, s = 1;
  for (const Stage& st : stages_) {
    const std::size_t m = n / static_cast<std::size_t>(st.radix);
    const Complex* tw = twiddles_.data() + st.offset;
    switch (st.radix) {
      case 2: stage<2>(x, y, m, s, tw, inverse); break;
      case 3: stage<3>(x, y, m, s, tw, inverse); break;
      case 4: stage<4>(x, y, m, s, tw, inverse); break;
      default: stage<5>(x, y, m, s, tw, inverse); break;
    }
    std::swap(x, y);
    n = m;
    s *= static_cast<std::size_t>(st.radix);
  }
  if (x != data) std::copy(x, x + size_, data);
}

Fft2d::Fft2d(std::size_t width, std::size_t height) : rows_(width), columns_(height) {}

void Fft2d::forward(std::vector<Complex>& image) const {
  const std::size_t w = width(), h = height();
  transformRows(rows_, image, h, false);
  std::vector<Complex> transposed(image.size());
  transpose(image, transposed, h, w);
  transformRows(columns_, transposed, w, false);
  image.swap(transposed);
}

void Fft2d::inverse(std::vector<Complex>& spectrum) const {
  const std::size_t w = width(), h = height();
  transformRows(columns_, spectrum, w, true);
  std::vector<Complex> image(spectrum.size());
  transpose(spectrum, image, w, h);
  transformRows(rows_, image, h, true);
  const float scale = 1.0f / static_cast<float>(w * h);
  for (Complex& v : image) v *= scale;
  spectrum.swap(image);
}

}  // namespace fovea::reference
