// RMSE, MAE, PSNR and SSIM on synthetic images whose answers are known by
// hand (values worked out from the definitions, not from the code).
#include "engine/image/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace fovea::image {
namespace {

GrayView view(const std::vector<float>& v, int w, int h) { return {w, h, v}; }

std::vector<float> step(int w, int h, int edgeColumn) {
  std::vector<float> v(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      v[static_cast<std::size_t>(y) * w + x] = x >= edgeColumn ? 1.f : 0.f;
  return v;
}

TEST(Metrics, IdenticalImagesHaveNoError) {
  const auto a = step(32, 16, 10);
  auto m = compare(view(a, 32, 16), view(a, 32, 16));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->rmse, 0.0);
  EXPECT_EQ(m->mae, 0.0);
  EXPECT_TRUE(std::isinf(m->psnrDb));
  EXPECT_NEAR(m->ssim, 1.0, 1e-12);
}

TEST(Metrics, ConstantOffset) {
  const std::vector<float> a(24 * 12, 0.5f), b(24 * 12, 0.6f);
  auto m = compare(view(a, 24, 12), view(b, 24, 12));
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->rmse, 0.1, 1e-7);
  EXPECT_NEAR(m->mae, 0.1, 1e-7);
  EXPECT_NEAR(m->maxAbs, 0.1, 1e-7);
  EXPECT_NEAR(m->psnrDb, 20.0, 1e-5);  // 10 log10(1 / 0.01)
  // No variance: SSIM is the luminance term (2·0.5·0.6 + C1)/(0.25 + 0.36 + C1).
  EXPECT_NEAR(m->ssim, 0.9836092443861661, 1e-6);
}

TEST(Metrics, ShiftedStepErrsInOneColumn) {
  const int w = 40, h = 8;
  const auto a = step(w, h, 20), b = step(w, h, 21);
  const GrayView va = view(a, w, h), vb = view(b, w, h);
  EXPECT_NEAR(rmse(va, vb), std::sqrt(1.0 / w), 1e-12);
  EXPECT_NEAR(meanAbsoluteError(va, vb), 1.0 / w, 1e-12);
  EXPECT_EQ(maxAbsoluteError(va, vb), 1.0);
  EXPECT_NEAR(psnrFromRmse(rmse(va, vb)), 10.0 * std::log10(w), 1e-9);
  // SSIM is 1 far from the edge and drops around it.
  const auto map = ssimMap(va, vb);
  EXPECT_NEAR(map[2], 1.0, 1e-9);
  EXPECT_NEAR(map[w - 3], 1.0, 1e-9);
  EXPECT_LT(map[20], 0.9);
  EXPECT_LT(ssim(va, vb), 1.0);
}

TEST(Metrics, MaskSelectsPixels) {
  const int w = 40, h = 8;
  const auto a = step(w, h, 20), b = step(w, h, 21);
  std::vector<float> left(a.size(), 0.f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < 10; ++x) left[static_cast<std::size_t>(y) * w + x] = 1.f;
  EXPECT_EQ(rmse(view(a, w, h), view(b, w, h), left), 0.0);
  EXPECT_EQ(maxAbsoluteError(view(a, w, h), view(b, w, h), left), 0.0);
}

TEST(Metrics, SsimHandComputedThreePixels) {
  // a = [0 1 0], b = a/2; at the centre pixel the truncated window has
  // weights g, 1, g with g = exp(−1/4.5): μx = 1/(1+2g), σx² = μx − μx²,
  // μy = μx/2, σy² = σx²/4, σxy = σx²/2.
  const std::vector<float> a{0.f, 1.f, 0.f}, b{0.f, 0.5f, 0.f};
  const auto map = ssimMap(view(a, 3, 1), view(b, 3, 1));
  EXPECT_NEAR(map[1], 0.6405719918266198, 1e-6);
}

TEST(Metrics, SizeMismatchFails) {
  const std::vector<float> a(12, 0.f), b(10, 0.f);
  EXPECT_FALSE(compare(view(a, 4, 3), view(b, 5, 2)));
  EXPECT_FALSE(compare(view(a, 4, 3), view(a, 3, 3)));
}

TEST(Metrics, GaussianBlurKeepsConstantsAndMean) {
  const std::vector<double> c(20 * 10, 0.25);
  for (double v : gaussianBlur(c, 20, 10, 2.0)) EXPECT_NEAR(v, 0.25, 1e-12);
  std::vector<double> impulse(21 * 21, 0.0);
  impulse[10 * 21 + 10] = 1.0;
  const auto blurred = gaussianBlur(impulse, 21, 21, 1.0);
  double sum = 0.0;
  for (double v : blurred) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-9);  // the window lies inside: nothing renormalised
  EXPECT_GT(blurred[10 * 21 + 10], blurred[10 * 21 + 11]);
}

}  // namespace
}  // namespace fovea::image
