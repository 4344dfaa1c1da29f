// The SSAO kernel and noise: hemisphere, density, prefix spread, determinism.
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "engine/ao/ssao_kernel.hpp"

namespace fovea::ao {
namespace {

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

TEST(SsaoKernel, SamplesLieInTheUpperHemisphereWithinTheRadius) {
  for (int i = 0; i < maxSsaoKernelSize; ++i) {
    const glm::vec3 s = ssaoKernelSample(i);
    const float length = glm::length(s);
    EXPECT_LE(length, 1.0f + 1e-6f) << i;
    EXPECT_GE(length, static_cast<float>(ssaoMinSampleLength) - 1e-6f) << i;
    // Elevation at least ssaoMinElevationZ: never in the tangent plane.
    EXPECT_GE(s.z / length, static_cast<float>(ssaoMinElevationZ) - 1e-6f) << i;
  }
}

TEST(SsaoKernel, IsDenserNearTheCentre) {
  int inner = 0;  // samples in the inner half of the radius (1/8 of the volume)
  for (int i = 0; i < maxSsaoKernelSize; ++i) inner += glm::length(ssaoKernelSample(i)) < 0.5f;
  EXPECT_GT(inner, maxSsaoKernelSize / 2);
}

// A prefix of n random cosine-weighted directions has a mean whose tangential
// part has standard deviation sqrt(1/(2n)) (≈ 20° off the normal at n = 4,
// ≈ 10° at n = 16). The low-discrepancy order must do better than a typical
// random set at every prefix: within 15° for n ≥ 4 and 4° for n ≥ 16 (the
// worst measured prefixes are 13.0° at n = 5 and 3.3° at n = 29). And each
// prefix of at least 4 samples has one sample in every azimuth quadrant.
TEST(SsaoKernel, EveryPrefixIsWellSpread) {
  glm::dvec3 sum(0.0);
  std::set<int> quadrants;
  for (int n = 1; n <= maxSsaoKernelSize; ++n) {
    const glm::dvec3 s(ssaoKernelSample(n - 1));
    sum += glm::normalize(s);
    quadrants.insert(static_cast<int>(std::floor(
        std::fmod(std::atan2(s.y, s.x) + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi) /
        (0.5 * std::numbers::pi))));
    if (n < 4) continue;
    const double offNormalDeg = degrees(std::atan2(std::hypot(sum.x, sum.y), sum.z));
    EXPECT_LT(offNormalDeg, n >= 16 ? 4.0 : 15.0) << "prefix " << n;
    EXPECT_EQ(quadrants.size(), 4u) << "prefix " << n;
  }
}

TEST(SsaoKernel, IsTheSameForEveryKernelSize) {
  auto k8 = ssaoKernel(8), k64 = ssaoKernel(64);
  ASSERT_TRUE(k8 && k64);
  for (int i = 0; i < 8; ++i) EXPECT_EQ((*k8)[i], (*k64)[i]);
}

TEST(SsaoKernel, RejectsSizesOutsideOneToSixtyFour) {
  EXPECT_FALSE(ssaoKernel(0));
  EXPECT_FALSE(ssaoKernel(65));
  EXPECT_NE(ssaoKernel(-3).error().message.find("outside [1, 64]"), std::string::npos);
}

TEST(SsaoNoise, HoldsSixteenEvenlySpacedUnitRotations) {
  const SsaoNoise noise = ssaoRotationNoise();
  std::set<int> steps;
  for (const glm::vec2& r : noise) {
    EXPECT_NEAR(glm::length(r), 1.0f, 1e-6f);
    const double turn = std::atan2(r.y, r.x) / (2.0 * std::numbers::pi);
    const double step = std::fmod(turn + 1.0, 1.0) * 16.0 - 0.5;
    EXPECT_NEAR(step, std::round(step), 1e-5);
    steps.insert(static_cast<int>(std::lround(step)));
  }
  EXPECT_EQ(steps.size(), 16u);
  // Horizontal neighbours differ by at least a quarter turn (no visible streaks).
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const glm::vec2 a = noise[y * 4 + x], b = noise[y * 4 + (x + 1) % 4];
      EXPECT_LT(glm::dot(a, b), 0.01f) << x << "," << y;
    }
}

TEST(RadicalInverse, MirrorsTheDigits) {
  EXPECT_EQ(radicalInverse(0, 2), 0.0);
  EXPECT_EQ(radicalInverse(1, 2), 0.5);
  EXPECT_EQ(radicalInverse(6, 2), 0.375);               // 110b -> 0.011b
  EXPECT_NEAR(radicalInverse(5, 3), 7.0 / 9.0, 1e-15);  // 12 (base 3) -> 0.21
}

}  // namespace
}  // namespace fovea::ao
