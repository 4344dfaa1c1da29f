// The JND metric against its definition (jnd.hpp, docs/metrics.md), on
// synthetic stimuli whose answers are derived here by hand: a grating at a
// band's centre frequency and threshold contrast is 1 JND wherever it is
// seen; the threshold rises by exp(k·f·E) off the gaze; a broad step of ΔL
// on L is ΔL / (L·C_t) of the coarsest band.
#include "engine/reference/jnd.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "engine/reference/contrast_sensitivity.hpp"

namespace fovea::reference {
namespace {

constexpr double kMeanCdM2 = 50.0;

// Barten 1999, Eq. 3.26, written out again from the book's form.
double barten(double u, double L, double w) {
  const double a =
      540.0 * std::pow(1.0 + 0.7 / L, -0.2) / (1.0 + 12.0 / (w * std::pow(1.0 + u / 3.0, 2.0)));
  const double b = 0.3 * std::pow(1.0 + 100.0 / L, 0.15);
  return a * u * std::exp(-b * u) * std::sqrt(1.0 + 0.06 * std::exp(b * u));
}

// The paper's display at half its render size (640 × 360, ≈ 15 px/deg):
// quick to transform, and band 2 (1/8 cycle per pixel) lands near 1.9 cpd.
constexpr int kW = 640, kH = 360;
foveation::DisplayGeometry display() {
  return foveation::DisplayGeometry::paper().withRenderSize({kW, kH});
}

double fieldDeg() {
  const auto d = display();  // the field is physical: the same at any render size
  return 2.0 * std::atan(d.widthCm / 2.0 / d.viewingDistanceCm) * 180.0 / std::numbers::pi;
}

// The threshold at render pixel `p` for band `band`, from the model's formula.
double threshold(glm::dvec2 p, glm::dvec2 gaze, int band, double k,
                 const foveation::DisplayGeometry& d = display()) {
  const double f = 0.5 * std::pow(2.0, -band) * d.pixelsPerDegree(p);
  return std::exp(k * f * d.eccentricityDeg(p, gaze)) / barten(f, kMeanCdM2, fieldDeg());
}

// A gaze on the test pixel's row at eccentricity `deg` from it (bisection on
// the display geometry, to its left).
glm::dvec2 gazeAt(glm::dvec2 p, double deg, const foveation::DisplayGeometry& d = display()) {
  double lo = 0.0, hi = p.x + 2000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (d.eccentricityDeg(p, {p.x - mid, p.y}) < deg ? lo : hi) = mid;
  }
  return {p.x - 0.5 * (lo + hi), p.y};
}

struct Images {
  std::vector<float> test, reference;
  int width = kW, height = kH;
  image::GrayView testView() const { return {width, height, test}; }
  image::GrayView referenceView() const { return {width, height, reference}; }
};

// A vertical grating of contrast c at 1/8 cycle per pixel (band 2), its
// crests on the pixel centres x ≡ 2 (mod 8), on a uniform mean.
Images grating(double contrast) {
  Images im;
  im.reference.assign(kW * kH, static_cast<float>(kMeanCdM2));
  im.test.resize(im.reference.size());
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double phase = 2.0 * std::numbers::pi * (x + 0.5) / 8.0 - std::numbers::pi / 8.0;
      im.test[y * kW + x] = static_cast<float>(kMeanCdM2 * (1.0 + contrast * std::sin(phase)));
    }
  return im;
}

const glm::dvec2 kCrest{322.5, 180.5};  // x = 322 ≡ 2 (mod 8), near the centre

float mapAt(const std::vector<float>& map, glm::dvec2 p, int width = kW) {
  return map[static_cast<std::size_t>(p.y) * width + static_cast<std::size_t>(p.x)];
}

TEST(Barten, TheLibraryFormulaIsTheBooksAndPeaksNearThreeCpd) {
  for (double u : {0.25, 1.0, 3.3, 8.0, 20.0})
    EXPECT_NEAR(bartenSensitivity(u, kMeanCdM2, 43.0) / barten(u, kMeanCdM2, 43.0), 1.0, 1e-12)
        << u;
  // No overflow far beyond the eye's limit, where exp(b·u) alone is infinite.
  EXPECT_GE(bartenSensitivity(5000.0, kMeanCdM2, 43.0), 0.0);
  EXPECT_TRUE(std::isfinite(1.0 / contrastThreshold(0.0, 5000.0, 0.0435, kMeanCdM2, 43.0)));
  EXPECT_GT(barten(3.3, kMeanCdM2, 43.0), barten(1.0, kMeanCdM2, 43.0));
  EXPECT_GT(barten(3.3, kMeanCdM2, 43.0), barten(8.0, kMeanCdM2, 43.0));
}

TEST(Jnd, AGratingAtThresholdIsOneJndAtTheGazeAndAtTenAndTwentyDegrees) {
  const JndSettings settings;
  for (double e : {0.0, 10.0, 20.0}) {
    const glm::dvec2 gaze = gazeAt(kCrest, e);
    ASSERT_NEAR(display().eccentricityDeg(kCrest, gaze), e, 1e-6);
    const double c = threshold(kCrest, gaze, 2, settings.k);
    ASSERT_LT(c, 1.0) << "the grating must keep the luminance positive";
    const Images im = grating(c);
    auto result = jnd(im.testView(), im.referenceView(), display(), gaze, settings);
    ASSERT_TRUE(result) << result.error().message;
    EXPECT_NEAR(mapAt(result->map, kCrest), 1.0, 0.1) << "E = " << e;
  }
}

TEST(Jnd, TwiceTheContrastIsTwiceTheJnd) {
  const glm::dvec2 gaze = gazeAt(kCrest, 10.0);
  const double c = threshold(kCrest, gaze, 2, JndSettings{}.k);
  auto once = jnd(grating(c).testView(), grating(c).referenceView(), display(), gaze);
  const Images twice = grating(2.0 * c);
  auto doubled = jnd(twice.testView(), twice.referenceView(), display(), gaze);
  ASSERT_TRUE(once && doubled);
  EXPECT_NEAR(mapAt(doubled->map, kCrest) / mapAt(once->map, kCrest), 2.0, 1e-3);
}

TEST(Jnd, AGratingTwentyDegreesFromTheGazeIsFainterByExpKfE) {
  const JndSettings settings;
  const glm::dvec2 atGaze = kCrest, away = gazeAt(kCrest, 20.0);
  const Images im = grating(threshold(kCrest, atGaze, 2, settings.k));
  auto seen = jnd(im.testView(), im.referenceView(), display(), atGaze, settings);
  auto peripheral = jnd(im.testView(), im.referenceView(), display(), away, settings);
  ASSERT_TRUE(seen && peripheral);
  // Same pixel, same frequency in cpd: only the eccentricity term differs.
  const double f = 0.125 * display().pixelsPerDegree(kCrest);
  const double predicted = std::exp(-settings.k * f * 20.0);
  EXPECT_NEAR(mapAt(peripheral->map, kCrest) / mapAt(seen->map, kCrest) / predicted, 1.0, 0.02);
  EXPECT_LT(predicted, 0.5);  // a strong effect: the check is not vacuous
}

TEST(Jnd, ABroadStepIsItsWeberContrastOverTheCoarsestBandsThreshold) {
  constexpr double kStep = 0.05;  // ΔL / L
  // Full size (1280 × 720): the coarsest band's filter is some 128 px wide.
  const auto full = foveation::DisplayGeometry::paper();
  Images im;
  im.width = 1280;
  im.height = 720;
  im.reference.assign(1280 * 720, static_cast<float>(kMeanCdM2));
  im.test = im.reference;
  for (int y = 0; y < 720; ++y)
    for (int x = 640; x < 1280; ++x)
      im.test[y * 1280 + x] = static_cast<float>(kMeanCdM2 * (1.0 + kStep));
  // 384 px from the step and from where the mirrored padding wraps round.
  const glm::dvec2 p{1024.5, 360.5};
  for (double e : {0.0, 10.0}) {
    const glm::dvec2 gaze = gazeAt(p, e, full);
    auto result = jnd(im.testView(), im.referenceView(), full, gaze);
    ASSERT_TRUE(result) << result.error().message;
    const double expected = kStep / threshold(p, gaze, kJndBands - 1, JndSettings{}.k, full);
    EXPECT_NEAR(mapAt(result->map, p, 1280) / expected, 1.0, 0.05) << "E = " << e;
  }
}

TEST(Jnd, AChangeBesideABlackRegionStaysOnTheBrightSide) {
  // Black (the panel's 0.2 cd/m²) on the left, 100 cd/m² on the right; the
  // test brightens the right half by 0.8 %, about one 8-bit code. Nothing
  // changed in the black half, but the bands ring across the edge (their
  // sum does not), and a Weber contrast magnifies that where the mean is
  // dark: the local means' Gaussians (which cannot ring below 0) and the
  // glare floor keep it within a few times the change's own JND, where a
  // sharp spectral low-pass as the mean made it thousands. Known and
  // documented (docs/metrics.md, Limits): no contrast masking at the edge.
  Images im;
  im.reference.assign(kW * kH, 0.2f);
  im.test = im.reference;
  for (int y = 0; y < kH; ++y)
    for (int x = kW / 2; x < kW; ++x) {
      im.reference[y * kW + x] = 100.0f;
      im.test[y * kW + x] = 100.8f;
    }
  auto result = jnd(im.testView(), im.referenceView(), display(), display().centrePx());
  ASSERT_TRUE(result) << result.error().message;
  float dark = 0.0f, nearEdge = 0.0f, bright = 0.0f;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const float v = result->map[y * kW + x];
      (x < kW / 2 - 64 ? dark
       : x < kW / 2    ? nearEdge
                       : bright) = std::max(x < kW / 2 - 64 ? dark
                                         : x < kW / 2    ? nearEdge
                                                         : bright,
                                         v);
    }
  EXPECT_GT(bright, 1.0f) << "the change itself is visible";
  EXPECT_LT(dark, 3.0f * bright) << "dark side " << dark << " JND, bright side " << bright;
  EXPECT_LT(nearEdge, 6.0f * bright) << "beside the edge " << nearEdge << " JND";
}

TEST(Jnd, IdenticalImagesAreExactlyZeroEverywhere) {
  const Images im = grating(0.3);
  auto result = jnd(im.testView(), im.testView(), display(), display().centrePx());
  ASSERT_TRUE(result);
  for (float v : result->map) ASSERT_EQ(v, 0.0f);
  EXPECT_EQ(result->summary.all.max, 0.0);
  EXPECT_EQ(result->summary.all.pooled, 0.0);
  EXPECT_EQ(result->summary.all.shareAbove1, 0.0);
  EXPECT_EQ(result->summary.all.pixels, static_cast<std::size_t>(kW * kH));
}

TEST(Jnd, ANanOrANegativeLuminanceIsAClearErrorNamingThePixel) {
  Images im = grating(0.1);
  im.test[5 * kW + 7] = std::numeric_limits<float>::quiet_NaN();
  auto result = jnd(im.testView(), im.referenceView(), display(), display().centrePx());
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("test image's pixel (7, 5) is nan"), std::string::npos)
      << result.error().message;
  im = grating(0.1);
  im.reference[3] = -1.0f;
  result = jnd(im.testView(), im.referenceView(), display(), display().centrePx());
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("reference image's pixel (3, 0) is -1"), std::string::npos)
      << result.error().message;
  const Images small{std::vector<float>(64 * 36, 1.0f), {}};
  result = jnd({64, 36, small.test}, grating(0.1).referenceView(), display(), display().centrePx());
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("64x36"), std::string::npos) << result.error().message;
}

TEST(JndSummary, PercentileShareAndMinkowskiPoolingByHand) {
  // 100 pixels: 0, 0.02, …, 1.98; all at 3° (band 2–5°).
  std::vector<float> map(100);
  for (int i = 0; i < 100; ++i) map[i] = 0.02f * static_cast<float>(i);
  const std::vector<double> eccentricity(100, 3.0);
  const JndSummary s = summarizeJnd(map, eccentricity, 4.0);
  EXPECT_FLOAT_EQ(s.all.p99, 0.02f * 98);  // nearest rank: the 99th of 100 values
  EXPECT_FLOAT_EQ(s.all.max, 0.02f * 99);
  EXPECT_DOUBLE_EQ(s.all.shareAbove1, 0.49);  // 1.02 … 1.98
  double sum = 0.0, sum4 = 0.0;
  for (float v : map) {
    sum += v;
    sum4 += std::pow(static_cast<double>(v), 4.0);
  }
  EXPECT_NEAR(s.all.mean, sum / 100.0, 1e-12);
  EXPECT_NEAR(s.all.pooled, std::pow(sum4 / 100.0, 0.25), 1e-12);
  EXPECT_EQ(s.byEccentricity[1].pixels, 100u);
  EXPECT_EQ(s.byEccentricity[0].pixels, 0u);
  EXPECT_DOUBLE_EQ(s.byEccentricity[1].pooled, s.all.pooled);
}

}  // namespace
}  // namespace fovea::reference
