#pragma once
// Full-reference error measures between two single-channel images (AO maps
// in [0, 1]): RMSE, mean absolute error, PSNR and SSIM. docs/metrics.md
// states the method and constants. Foveated measures, which need the
// display model, live in engine/reference/foveated_metrics.hpp.
#include <span>
#include <vector>

#include "engine/core/result.hpp"

namespace fovea::image {

// A single-channel float image, rows in any consistent order (both images
// of a comparison must use the same one).
struct GrayView {
  int width = 0;
  int height = 0;
  std::span<const float> values;
};

struct ErrorMeasures {
  double rmse = 0.0;
  double mae = 0.0;
  double maxAbs = 0.0;
  double psnrDb = 0.0;  // +inf for identical images
  double ssim = 1.0;
};

// Fails unless both images are non-empty and of equal size.
core::Result<void> checkSameSize(const GrayView& a, const GrayView& b);

// Over the pixels whose weight is > 0 (all pixels when `mask` is empty),
// each pixel counted with its weight. An empty selection gives zeros.
double rmse(const GrayView& a, const GrayView& b, std::span<const float> mask = {});
double meanAbsoluteError(const GrayView& a, const GrayView& b, std::span<const float> mask = {});
double maxAbsoluteError(const GrayView& a, const GrayView& b, std::span<const float> mask = {});

// 10 log10(peak² / MSE), peak = 1 (the range of AO); +inf when MSE = 0.
double psnrFromRmse(double rmse, double peak = 1.0);

// Mean SSIM (Wang et al. 2004) with the standard constants: an 11 × 11
// Gaussian window of σ = 1.5, C1 = (0.01 L)², C2 = (0.03 L)², L = 1.
// The window is truncated at the border and renormalised there, so every
// pixel has an SSIM value.
std::vector<double> ssimMap(const GrayView& a, const GrayView& b);
double ssim(const GrayView& a, const GrayView& b);

// A Gaussian blur of standard deviation `sigmaPx` (pixels; ≤ 0 copies),
// separable, window ±ceil(3σ), truncated at the border and renormalised.
std::vector<double> gaussianBlur(std::span<const double> values, int width, int height,
                                 double sigmaPx);

// Every measure at once (one SSIM pass); checks sizes first.
core::Result<ErrorMeasures> compare(const GrayView& a, const GrayView& b);

}  // namespace fovea::image
