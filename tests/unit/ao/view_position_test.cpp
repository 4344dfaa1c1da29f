// Depth -> view position for the reversed-Z infinite projection: matches
// projecting forward, stays finite at the extremes, rejects other matrices.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/ao/view_position.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::ao {
namespace {

TEST(ViewPosition, InvertsTheProjectionFromNearPlaneToTenThousandMetres) {
  const glm::mat4 m = scene::reversedZInfinitePerspective(1.0f, 1.5f, 0.001f);
  auto p = reversedZProjection(m);
  ASSERT_TRUE(p) << p.error().message;
  const glm::ivec2 size(96, 64);
  // The near plane as the float matrix stores it (0.001f is not 0.001).
  for (double distance : {double(m[3][2]), 0.01, 1.0, 100.0, 1e4, 1e7}) {
    const glm::ivec2 pixel(17, 50);
    const double ndcX = (pixel.x + 0.5) / size.x * 2 - 1, ndcY = (pixel.y + 0.5) / size.y * 2 - 1;
    const glm::dvec3 expected(ndcX * distance / m[0][0], ndcY * distance / m[1][1], -distance);
    const glm::dvec4 clip = glm::dmat4(m) * glm::dvec4(expected, 1.0);
    const double depth = clip.z / clip.w;
    const glm::dvec3 got = viewPositionFromDepth(pixel, size, depth, *p);
    EXPECT_NEAR(got.z, expected.z, 1e-12 * distance) << distance;
    EXPECT_NEAR(got.x, expected.x, 1e-12 * distance) << distance;
    EXPECT_NEAR(got.y, expected.y, 1e-12 * distance) << distance;
  }
}

TEST(ViewPosition, SkyAndCorruptDepths) {
  const auto p = *reversedZProjection(scene::reversedZInfinitePerspective(1.0f, 1.0f, 0.05f));
  EXPECT_TRUE(isSkyDepth(0.0));
  EXPECT_TRUE(isSkyDepth(-1.0));
  EXPECT_TRUE(isSkyDepth(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_TRUE(isSkyDepth(1e-40));
  EXPECT_FALSE(isSkyDepth(1e-20));
  EXPECT_DOUBLE_EQ(viewZFromDepth(2.0, p), -double(0.05f));  // closer than near: clamped
  EXPECT_DOUBLE_EQ(viewZFromDepth(std::numeric_limits<double>::infinity(), p), -double(0.05f));
  EXPECT_TRUE(std::isfinite(viewZFromDepth(1e-29, p)));
}

TEST(ViewPosition, RejectsOtherProjections) {
  EXPECT_FALSE(reversedZProjection(glm::mat4(1.0f)));
  glm::mat4 conventional = scene::reversedZInfinitePerspective(1.0f, 1.0f, 0.05f);
  conventional[2][2] = -1.0f;  // a finite-far / conventional depth term
  auto r = reversedZProjection(conventional);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("reversed-Z infinite"), std::string::npos);
  glm::mat4 nan = scene::reversedZInfinitePerspective(1.0f, 1.0f, 0.05f);
  nan[0][0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(reversedZProjection(nan));
}

}  // namespace
}  // namespace fovea::ao
