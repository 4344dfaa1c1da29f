// Octahedral normal encoding: round-trip accuracy in RG16F and the inputs a
// broken mesh can produce.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/reference/octahedral.hpp"

namespace fovea::reference {
namespace {

double angleDeg(const glm::vec3& a, const glm::vec3& b) {
  const glm::dvec3 x = glm::normalize(glm::dvec3(a)), y = glm::normalize(glm::dvec3(b));
  return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)) * 180.0 / std::numbers::pi;
}

// A spherical Fibonacci set: evenly spread directions, poles and equator included
// by the extra cases below.
glm::vec3 fibonacciDirection(int i, int count) {
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - 2.0 * (i + 0.5) / count;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return glm::vec3(glm::dvec3(r * std::cos(golden * i), r * std::sin(golden * i), z));
}

TEST(Octahedral, HalfPrecisionRoundTripStaysUnderATenthOfADegree) {
  double worst = 0.0;
  constexpr int count = 200000;
  for (int i = 0; i < count; ++i) {
    const glm::vec3 n = fibonacciDirection(i, count);
    worst = std::max(worst, angleDeg(n, octahedralDecode(roundToHalf(octahedralEncode(n)))));
  }
  std::printf("worst RG16F round-trip error over %d directions: %.4f deg\n", count, worst);
  EXPECT_LT(worst, 0.1);
}

TEST(Octahedral, FullPrecisionRoundTripIsExactToFloatRounding) {
  for (int i = 0; i < 10000; ++i) {
    const glm::vec3 n = fibonacciDirection(i, 10000);
    EXPECT_LT(angleDeg(n, octahedralDecode(octahedralEncode(n))), 1e-3) << i;
  }
}

TEST(Octahedral, AxesEquatorAndUnnormalisedInputs) {
  const glm::vec3 cases[] = {{0, 0, 1},
                             {0, 0, -1},
                             {1, 0, 0},
                             {-1, 0, 0},
                             {0, 1, 0},
                             {0, -1, 0},
                             {1, 1, 0},
                             {-1, -1, 0},
                             {1, -1, -1},
                             {-0.0f, 0, -1},
                             {1e-20f, 0, -1e-20f},
                             {3, 4, -12}};
  for (const glm::vec3& n : cases) {
    const glm::vec2 e = octahedralEncode(n);
    EXPECT_LE(std::abs(e.x), 1.0f);
    EXPECT_LE(std::abs(e.y), 1.0f);
    EXPECT_LT(angleDeg(n, octahedralDecode(e)), 1e-3) << n.x << " " << n.y << " " << n.z;
  }
}

TEST(Octahedral, ZeroAndNonFiniteNormalsBecomePlusZ) {
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const glm::vec3& n : {glm::vec3(0.0f), glm::vec3(nan, 0, 1), glm::vec3(inf, 0, 0)}) {
    EXPECT_EQ(octahedralEncode(n), glm::vec2(0.0f));
    EXPECT_EQ(octahedralDecode(octahedralEncode(n)), glm::vec3(0, 0, 1));
  }
}

TEST(Octahedral, DecodeOfAnyInputIsUnitLength) {
  for (float x = -1.5f; x <= 1.5f; x += 0.125f)
    for (float y = -1.5f; y <= 1.5f; y += 0.125f)
      EXPECT_NEAR(glm::length(octahedralDecode({x, y})), 1.0f, 1e-6f) << x << " " << y;
}

}  // namespace
}  // namespace fovea::reference
