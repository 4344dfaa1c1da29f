// The GD-CSF model and the sample budget, against values worked out by hand
// and against each other (the per-pixel threshold form vs the direct formula).
#include "engine/foveation/gd_csf.hpp"

#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/foveation/sample_budget.hpp"

namespace fovea::foveation {
namespace {

using ::testing::HasSubstr;

TEST(GdCsf, CutoffFrequencyFollowsEquation2) {
  EXPECT_DOUBLE_EQ(cutoffFrequencyCpd(0.0), 43.1);
  EXPECT_DOUBLE_EQ(cutoffFrequencyCpd(3.118), 43.1 / 2.0);  // E2: half the foveal maximum
  EXPECT_NEAR(cutoffFrequencyCpd(10.0), 134.3858 / 13.118, 1e-12);
  EXPECT_NEAR(cutoffFrequencyCpd(60.0), 134.3858 / 63.118, 1e-12);
  EXPECT_DOUBLE_EQ(cutoffFrequencyCpd(-1.0), 43.1) << "negative eccentricity is clamped";
}

TEST(GdCsf, DisplayLimitOfThePaperSetup) {
  // A render pixel at the centre of 51 cm / 1280 px at 65 cm spans
  // 2·atan(0.5·0.03984375/65) = 0.0351212°, vertically (28.5 cm / 720 px)
  // 0.0348915°; mean 0.0350063° -> 28.5663 px/° -> f_d = 14.283 cpd.
  EXPECT_NEAR(displayLimitCpd(DisplayGeometry::paper()), 14.2831, 1e-3);
  // On the native grid (1920 px) the pixels are 2/3 the size: 21.42 cpd.
  EXPECT_NEAR(displayLimitCpd(DisplayGeometry::paper(), PixelGrid::native), 14.2831 * 1.5, 2e-3);
}

TEST(GdCsf, SampleCountsOfThePaperSetup) {
  const double fd = displayLimitCpd(DisplayGeometry::paper());
  const FoveationSettings paper;  // 2..32, s = 1
  EXPECT_EQ(samplesForEccentricity(0.0, fd, paper), 32);
  // n = 1 (the white spot) while fc >= f_d: E <= 134.3858/14.2831 - 3.118 = 6.2906°.
  EXPECT_NEAR(normalizedResolution(6.28, fd, 1.0), 1.0, 1e-12);
  EXPECT_LT(normalizedResolution(6.30, fd, 1.0), 1.0);
  // N >= 32 while round(2 + 30·n) >= 32, i.e. n >= 29.5/30, i.e. fc(E) >= (59/60)·f_d:
  // E <= E1·E2/((59/60)·f_d) - E2 = 134.3858/(0.9833333 · 14.283088) - 3.118
  //    = 134.3858/14.045037 - 3.118 = 9.568206 - 3.118 = 6.450206°,
  // f_d = 1/(0.0351212° + 0.0348917°) from the pixel angles above. 6.4502 is that
  // to four decimals (6e-6 off), hence 1e-4; the old hand value 6.4497 was 5e-4 off.
  EXPECT_NEAR(eccentricityThresholdDeg(32, fd, paper), 6.4502, 1e-4);
  EXPECT_EQ(samplesForEccentricity(6.44, fd, paper), 32);
  EXPECT_EQ(samplesForEccentricity(6.46, fd, paper), 31);
  // At 20°: fc = 134.3858/23.118 = 5.8130, n = 0.40699, N = round(2 + 12.2096) = 14.
  EXPECT_EQ(samplesForEccentricity(20.0, fd, paper), 14);
  // s = 2 doubles n: at 20°, n = 0.81397, N = round(2 + 24.419) = 26.
  EXPECT_EQ(samplesForEccentricity(20.0, fd, {2, 32, 2.0}), 26);
}

TEST(GdCsf, ThresholdFormEqualsTheDirectFormula) {
  const double fd = displayLimitCpd(DisplayGeometry::paper());
  std::mt19937 random(7);
  std::uniform_real_distribution<double> eccentricity(0.0, 80.0);
  for (const FoveationSettings settings :
       {FoveationSettings{}, FoveationSettings{4, 64, 1.5}, FoveationSettings{1, 1, 1.0}}) {
    for (int i = 0; i < 20000; ++i) {
      const double e = eccentricity(random);
      int counted = settings.minSamples;
      for (int k = settings.minSamples + 1; k <= settings.maxSamples; ++k)
        counted += e <= eccentricityThresholdDeg(k, fd, settings);
      ASSERT_EQ(counted, samplesForEccentricity(e, fd, settings)) << "E = " << e;
    }
  }
}

FoveationSettings settings(int nMin, int nMax, double scale) {
  FoveationSettings s;
  s.minSamples = nMin;
  s.maxSamples = nMax;
  s.scale = scale;
  return s;
}

TEST(GdCsf, SettingsAreValidated) {
  EXPECT_THAT(settings(0, 32, 1.0).validate("--nmin").error().message,
              HasSubstr("--nmin: Nmin = 0; expected 1 to Nmax (32)"));
  EXPECT_THAT(settings(2, 65, 1.0).validate("x").error().message,
              HasSubstr("Nmax = 65; expected 1 to 64"));
  EXPECT_THAT(settings(2, 32, 0.5).validate("--scale").error().message,
              HasSubstr("scale s = 0.5; expected a finite number >= 1"));
  EXPECT_FALSE(settings(2, 32, std::nan("")).validate("x"));
  EXPECT_TRUE(FoveationSettings{}.validate("x"));
}

TEST(SampleBudget, PerPixelCountMatchesTheDoubleModelAwayFromThresholds) {
  // The whole paper frame, gaze at Fig. 4's (1000, 500) of 1920 x 1080.
  const DisplayGeometry display = DisplayGeometry::paper();
  const glm::dvec2 gaze = glm::dvec2(1000.0, 500.0) * (2.0 / 3.0);
  const FoveationSettings settings;
  const SampleBudget budget = makeSampleBudget(display, gaze, settings);
  const double fd = displayLimitCpd(display);
  int differing = 0;
  double worstDistanceDeg = 0.0;
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x) {
      const double e = display.eccentricityDeg({x + 0.5, y + 0.5}, gaze);
      const int direct = samplesForEccentricity(e, fd, settings);
      const int perPixel = sampleCountAt(budget, x, y);
      if (direct == perPixel) continue;
      ++differing;
      // Only float rounding right at a threshold may decide otherwise.
      double nearest = 1e9;
      for (int k = settings.minSamples + 1; k <= settings.maxSamples; ++k)
        nearest = std::min(nearest, std::abs(e - eccentricityThresholdDeg(k, fd, settings)));
      worstDistanceDeg = std::max(worstDistanceDeg, nearest);
      EXPECT_EQ(std::abs(direct - perPixel), 1);
    }
  std::printf(
      "per-pixel vs direct: %d of 921600 pixels differ, all within %.2e deg of a "
      "threshold\n",
      differing, worstDistanceDeg);
  EXPECT_LT(worstDistanceDeg, 1e-3);
  EXPECT_LT(differing, 50);
  EXPECT_EQ(sampleCountAt(budget, 666, 333), 32);  // on the gaze
  EXPECT_LT(sampleCountAt(budget, 0, 719), 20);    // far corner
}

TEST(SampleBudget, StiffCasesStayInRange) {
  const DisplayGeometry display = DisplayGeometry::paper();
  for (const glm::dvec2 gaze :
       {glm::dvec2(-1e6, 0.0), glm::dvec2(1e9, 1e9), glm::dvec2(640.0, 360.0)}) {
    const SampleBudget budget = makeSampleBudget(display, gaze, {2, 32, 1.0});
    for (const glm::ivec2 p : {glm::ivec2(0, 0), glm::ivec2(1279, 719), glm::ivec2(640, 360)}) {
      const int n = sampleCountAt(budget, p.x, p.y);
      EXPECT_GE(n, 2);
      EXPECT_LE(n, 32);
    }
  }
  // A huge s makes everything the white spot; Nmin = Nmax gives a constant.
  const SampleBudget wide = makeSampleBudget(display, {0.0, 0.0}, {2, 32, 1e6});
  EXPECT_EQ(sampleCountAt(wide, 1279, 719), 32);
  const SampleBudget flat = makeSampleBudget(display, {0.0, 0.0}, {8, 8, 1.0});
  EXPECT_EQ(sampleCountAt(flat, 1279, 719), 8);
}

}  // namespace
}  // namespace fovea::foveation
