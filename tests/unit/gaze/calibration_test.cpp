// The 9-point calibration check: targets, angular error, suggested scale.
#include "engine/gaze/calibration_check.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace fovea::gaze {
namespace {

const foveation::DisplayGeometry display = foveation::DisplayGeometry::paper();

// The angle between two screen points by the law of cosines on cm vectors
// (written independently of DisplayGeometry::eccentricityDeg).
double lawOfCosinesDeg(glm::dvec2 aPx, glm::dvec2 bPx) {
  const auto cm = [](glm::dvec2 p) {
    return glm::dvec3((p.x / 1280.0 - 0.5) * 51.0, (0.5 - p.y / 720.0) * 28.5, -65.0);
  };
  const glm::dvec3 a = cm(aPx), b = cm(bPx);
  const double la = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  const double lb = std::sqrt(b.x * b.x + b.y * b.y + b.z * b.z);
  const glm::dvec3 d = a - b;
  const double c2 = d.x * d.x + d.y * d.y + d.z * d.z;
  return std::acos((la * la + lb * lb - c2) / (2 * la * lb)) * 180.0 / std::numbers::pi;
}

TEST(CalibrationCheck, TargetsAt10_50_90Percent) {
  const auto targets = CalibrationCheck::targets(display, 0.1);
  EXPECT_EQ(targets[0], glm::dvec2(128, 72));
  EXPECT_EQ(targets[4], glm::dvec2(640, 360));
  EXPECT_EQ(targets[8], glm::dvec2(1152, 648));
  EXPECT_EQ(targets[5], glm::dvec2(1152, 360));
}

TEST(CalibrationCheck, MeasuresAConstantOffset) {
  CalibrationCheck check(display, 100.0);
  const glm::dvec2 offset{20.0, -15.0};
  std::vector<GazeSample> samples;
  for (double t = 100.0; t < check.endSec(); t += 0.004) {
    const int target = check.targetIndexAt(t);
    ASSERT_GE(target, 0);
    const auto where = CalibrationCheck::targets(display, 0.1)[target];
    // While settling, the eye is elsewhere: these samples must be ignored.
    const bool settling = std::fmod(t - 100.0, 1.4) < 0.6 - 1e-9;
    samples.push_back(
        {t, settling ? glm::dvec2(0, 0) : where + offset, true, 1.0f, GazeSource::synthetic});
  }
  samples.push_back({120.0, {1, 1}, false, 0.0f, GazeSource::synthetic});  // ignored (invalid)
  check.addSamples(samples);
  EXPECT_TRUE(check.finished(check.endSec() + 0.01));
  auto result = check.result();
  ASSERT_TRUE(result) << result.error().message;
  double mean = 0.0;
  for (int i = 0; i < 9; ++i) {
    const double expected = lawOfCosinesDeg(result->targetsPx[i] + offset, result->targetsPx[i]);
    EXPECT_NEAR(result->errorDeg[i], expected, 1e-6) << i;
    mean += expected / 9.0;
  }
  EXPECT_NEAR(result->meanErrorDeg, mean, 1e-6);
  // 25 px at ~28.5 px/deg: about 0.8-0.9 deg.
  EXPECT_GT(result->meanErrorDeg, 0.75);
  EXPECT_LT(result->meanErrorDeg, 0.95);
  // f_d = half of 2 / (0.0351212 + 0.0348917) px/deg = 14.283 cpd.
  EXPECT_NEAR(result->displayLimitCpd, 1.0 / (0.0351212099 + 0.0348916595), 1e-6);
  EXPECT_NEAR(result->suggestedScale,
              1.0 + result->meanErrorDeg * result->displayLimitCpd / (43.1 * 3.118), 1e-9);
}

TEST(CalibrationCheck, SuggestedScaleByHand) {
  // White spot at s = 1: 3.118 (43.1 / 14.283 - 1) = 6.2907 deg. One degree of error:
  // s = 14.283 / 43.1 (1 + 7.2907 / 3.118) = 1.10628.
  EXPECT_NEAR(suggestedCalibrationScale(1.0, 14.283, 43.1, 3.118), 1.10628, 1e-5);
  EXPECT_DOUBLE_EQ(suggestedCalibrationScale(0.0, 14.283, 43.1, 3.118), 1.0);
  // A display finer than the fovea resolves (f_d > E1) has no white spot at s = 1:
  // s = 50 / 43.1 (1 + 0.5 / 3.118) = 1.34612.
  EXPECT_NEAR(suggestedCalibrationScale(0.5, 50.0, 43.1, 3.118), 1.34612, 1e-5);
}

TEST(CalibrationCheck, NamesTargetsWithoutSamples) {
  CalibrationCheck check(display, 0.0);
  std::vector<GazeSample> samples{{0.7, {128, 72}, true, 1.0f, GazeSource::mouse}};
  check.addSamples(samples);
  auto result = check.result();
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("target(s) 2, 3, 4, 5, 6, 7, 8, 9 of 9"), std::string::npos)
      << result.error().message;
}

}  // namespace
}  // namespace fovea::gaze
