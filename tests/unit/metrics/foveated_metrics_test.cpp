// Foveated measures on synthetic differences with known answers.
#include "engine/reference/foveated_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "engine/foveation/gd_csf.hpp"

namespace fovea::reference {
namespace {

constexpr int kW = 320, kH = 180;

foveation::DisplayGeometry display() {
  return foveation::DisplayGeometry::paper().withRenderSize({kW, kH});
}

image::GrayView view(const std::vector<float>& v) { return {kW, kH, v}; }

TEST(FoveatedMetrics, SigmaHalvesTheResponseAtTheCutoff) {
  EXPECT_EQ(visibilitySigmaPx(0.0, 30.0), 0.0);  // 43 cpd > 15 cpd Nyquist
  const double ppd = 30.0, e = 40.0;
  const double sigma = visibilitySigmaPx(e, ppd);
  const double f = foveation::cutoffFrequencyCpd(e) / ppd;
  EXPECT_NEAR(std::exp(-2.0 * std::numbers::pi * std::numbers::pi * sigma * sigma * f * f), 0.5,
              1e-12);
}

TEST(FoveatedMetrics, ConstantOffsetIsFullyVisibleEverywhere) {
  const std::vector<float> a(kW * kH, 0.4f), b(kW * kH, 0.5f);
  auto e = foveatedErrors(view(a), view(b), display(), {kW / 2.0, kH / 2.0}, {});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->visibleRmse, 0.1, 1e-6);
  std::size_t pixels = 0;
  for (const auto& band : e->bands) {
    pixels += band.pixels;
    if (band.pixels) {
      EXPECT_NEAR(band.rmse, 0.1, 1e-6);
    }
  }
  EXPECT_EQ(pixels, static_cast<std::size_t>(kW * kH));
}

TEST(FoveatedMetrics, PixelCheckerboardIsVisibleOnlyNearTheGaze) {
  // ±0.1 at the Nyquist frequency: resolved at the fovea (fc = 43 cpd above
  // the display's limit), filtered away in the periphery.
  std::vector<float> a(kW * kH, 0.5f), b(kW * kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) b[y * kW + x] = ((x + y) % 2) ? 0.6f : 0.4f;
  const glm::dvec2 gaze{10.5, 10.5};
  const auto visible = visibleDifference(view(a), view(b), display(), gaze);
  EXPECT_NEAR(std::abs(visible[10 * kW + 10]), 0.1, 1e-6);
  EXPECT_LT(std::abs(visible[(kH - 5) * kW + (kW - 5)]), 0.05);  // attenuated
  auto e = foveatedErrors(view(a), view(b), display(), gaze, {});
  ASSERT_TRUE(e);
  EXPECT_NEAR(e->bands[0].rmse, 0.1, 1e-6);  // raw band errors are unfiltered
  EXPECT_LT(e->visibleRmse, 0.1);
}

TEST(FoveatedMetrics, BandsAndWhiteSpotSeparateTheError) {
  const glm::dvec2 gaze{kW / 2.0, kH / 2.0};
  const auto ecc = eccentricityMapDeg(display(), gaze);
  std::vector<float> a(kW * kH, 0.5f), b = a, spot(kW * kH, 0.f);
  for (std::size_t i = 0; i < ecc.size(); ++i) {
    if (ecc[i] > 20.0) b[i] = 0.7f;
    if (ecc[i] < 2.0) spot[i] = 1.f;
  }
  auto e = foveatedErrors(view(a), view(b), display(), gaze, spot);
  ASSERT_TRUE(e);
  EXPECT_EQ(e->whiteSpotRmse, 0.0);
  EXPECT_GT(e->whiteSpotPixels, 0u);
  for (int band = 0; band < 4; ++band) EXPECT_EQ(e->bands[band].rmse, 0.0);
  ASSERT_GT(e->bands[4].pixels, 0u);
  EXPECT_NEAR(e->bands[4].rmse, 0.2, 1e-6);
  EXPECT_NEAR(e->bands[4].mae, 0.2, 1e-6);
}

TEST(FoveatedMetrics, PreparedFieldGivesTheSameErrorsAsOnePair) {
  // bench low-passes each image once and subtracts; the filter is linear, so
  // that must equal low-passing the difference.
  std::vector<float> a(kW * kH), b(kW * kH), spot(kW * kH, 0.f);
  std::uint32_t state = 12345;
  auto next = [&] {
    return static_cast<float>((state = state * 1664525u + 1013904223u) >> 8) / 16777216.0f;
  };
  for (int i = 0; i < kW * kH; ++i) {
    a[i] = next();
    b[i] = 0.5f * a[i] + 0.5f * next();
    spot[i] = i % 7 == 0 ? 1.f : 0.f;
  }
  const glm::dvec2 gaze{40.0, 150.0};
  auto whole = foveatedErrors(view(a), view(b), display(), gaze, spot);
  const FoveationField field(display(), gaze);
  auto prepared =
      foveatedErrors(view(a), view(b), field.lowPass(view(a)), field.lowPass(view(b)), field, spot);
  ASSERT_TRUE(whole);
  ASSERT_TRUE(prepared);
  EXPECT_GT(whole->visibleRmse, 0.01);
  EXPECT_NEAR(prepared->visibleRmse, whole->visibleRmse, 1e-12);
  EXPECT_EQ(prepared->whiteSpotRmse, whole->whiteSpotRmse);
  for (std::size_t band = 0; band < whole->bands.size(); ++band) {
    EXPECT_EQ(prepared->bands[band].pixels, whole->bands[band].pixels);
    EXPECT_EQ(prepared->bands[band].rmse, whole->bands[band].rmse);
  }
  const std::vector<double> shortLowPass(10, 0.0);
  EXPECT_FALSE(foveatedErrors(view(a), view(b), shortLowPass, shortLowPass, field, spot));
}

TEST(FoveatedMetrics, WrongSizesFail) {
  const std::vector<float> a(kW * kH, 0.f);
  const std::vector<float> small(10, 0.f);
  EXPECT_FALSE(foveatedErrors(view(a), view(a), display().withRenderSize({10, 10}), {}, {}));
  EXPECT_FALSE(foveatedErrors(view(a), view(a), display(), {}, small));
}

}  // namespace
}  // namespace fovea::reference
