#include "engine/anim/centripetal_spline.hpp"

#include <cmath>

#include <gtest/gtest.h>

using fovea::anim::CentripetalSpline;

namespace {

const std::vector<glm::vec3> kWindingPath = {
    {0, 1.7f, 0}, {0.5f, 1.7f, -4}, {3, 2.5f, -6}, {3.2f, 1.7f, -12}, {-2, 1.7f, -13}};

void expectFinite(const glm::dvec3& v) {
  EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
}

}  // namespace

TEST(CentripetalSpline, EvenCollinearPointsGiveAStraightUnitSpeedLine) {
  // Knots 0, 1, 2, 3 (|ΔP|^½ = 1); every tangent is (1,0,0)/1 − (2,0,0)/2 + (1,0,0)/1 = (1,0,0),
  // so the curve is x = t exactly.
  const CentripetalSpline spline({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  EXPECT_DOUBLE_EQ(spline.knotLength(), 3.0);
  EXPECT_NEAR(spline.arcLength(), 3.0, 1e-9);
  EXPECT_NEAR(spline.position(1.5).x, 1.5, 1e-12);
  EXPECT_NEAR(spline.derivative(0.2).x, 1.0, 1e-12);
  EXPECT_NEAR(spline.atDistance(2.25).x, 2.25, 1e-9);
}

TEST(CentripetalSpline, KnotsAreSquareRootsOfChords) {
  const CentripetalSpline spline({{0, 0, 0}, {4, 0, 0}, {4, 9, 0}});
  EXPECT_DOUBLE_EQ(spline.knotOfPoint(1), 2.0);
  EXPECT_DOUBLE_EQ(spline.knotOfPoint(2), 5.0);
}

TEST(CentripetalSpline, PassesThroughItsPoints) {
  const CentripetalSpline spline(kWindingPath);
  for (std::size_t i = 0; i < kWindingPath.size(); ++i) {
    const glm::dvec3 p = spline.position(spline.knotOfPoint(i));
    EXPECT_NEAR(glm::distance(p, glm::dvec3(kWindingPath[i])), 0.0, 1e-5) << "key " << i;
  }
}

TEST(CentripetalSpline, IsC1AtTheKeys) {
  const CentripetalSpline spline(kWindingPath);
  for (std::size_t i = 1; i + 1 < kWindingPath.size(); ++i) {
    const double t = spline.knotOfPoint(i);
    const glm::dvec3 left = spline.derivative(t - 1e-9);
    const glm::dvec3 right = spline.derivative(t + 1e-9);
    EXPECT_LT(glm::distance(left, right), 1e-6 * glm::length(left)) << "key " << i;
    // The position is continuous too.
    EXPECT_LT(glm::distance(spline.position(t - 1e-9), spline.position(t + 1e-9)), 1e-7);
  }
}

TEST(CentripetalSpline, ArcLengthParameterGivesConstantSpeed) {
  const CentripetalSpline spline(kWindingPath);
  const int steps = 2000;
  const double step = spline.arcLength() / steps;
  double sum = 0.0, sumSquares = 0.0;
  glm::dvec3 previous = spline.atDistance(0.0);
  for (int i = 1; i <= steps; ++i) {
    const glm::dvec3 p = spline.atDistance(i * step);
    const double speed = glm::distance(p, previous) / step;
    sum += speed;
    sumSquares += speed * speed;
    previous = p;
  }
  const double mean = sum / steps;
  const double deviation = std::sqrt(std::max(0.0, sumSquares / steps - mean * mean));
  EXPECT_NEAR(mean, 1.0, 1e-3);
  EXPECT_LT(deviation / mean, 0.01);
}

TEST(CentripetalSpline, DegenerateInputsStayFinite) {
  const CentripetalSpline single({{1, 2, 3}});
  EXPECT_EQ(single.segmentCount(), 0u);
  EXPECT_DOUBLE_EQ(single.arcLength(), 0.0);
  EXPECT_EQ(single.atDistance(5.0), glm::dvec3(1, 2, 3));
  expectFinite(single.derivative(0.0));

  // Keys 0.1 mm apart and exact duplicates merge into one point each.
  const CentripetalSpline close({{0, 0, 0}, {0.0001f, 0, 0}, {0, 0, 0}, {2, 0, 0}, {2, 0, 0}});
  EXPECT_EQ(close.points().size(), 2u);
  expectFinite(close.atDistance(1.0));
  EXPECT_NEAR(close.atDistance(1.0).x, 1.0, 1e-6);

  // A hairpin: back the way it came.
  const CentripetalSpline hairpin({{0, 0, 0}, {1, 0, 0}, {0, 0, 0}});
  for (int i = 0; i <= 100; ++i) expectFinite(hairpin.atDistance(hairpin.arcLength() * i / 100));

  const CentripetalSpline empty({});
  EXPECT_EQ(empty.points().size(), 1u);
}
