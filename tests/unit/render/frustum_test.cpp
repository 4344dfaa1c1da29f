// Frustum culling of world boxes against the engine's reversed-Z infinite
// projection, and a conventional one: what is certainly outside is culled,
// everything that touches the view is kept.
#include <limits>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/render/frustum.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::render {
namespace {

scene::Aabb box(glm::vec3 center, float halfSize) {
  return {center - glm::vec3(halfSize), center + glm::vec3(halfSize)};
}

// Camera at the origin looking down −Z, 90° vertical field, square image.
Frustum cameraAtOrigin() {
  const glm::mat4 projection =
      scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 2.0f, 1.0f, 0.1f);
  return frustumFromViewProjection(projection);
}

TEST(Frustum, KeepsBoxesInFrontAndCullsThoseBehindOrBeside) {
  const Frustum frustum = cameraAtOrigin();
  EXPECT_TRUE(intersects(frustum, box({0, 0, -5}, 1)));
  EXPECT_FALSE(intersects(frustum, box({0, 0, 5}, 1))) << "behind the camera";
  // The 90° frustum spans |x|, |y| <= −z: a box at x 7 … 9, z −6 … −4 is outside.
  EXPECT_FALSE(intersects(frustum, box({8, 0, -5}, 1))) << "right of the view";
  EXPECT_FALSE(intersects(frustum, box({-8, 0, -5}, 1))) << "left";
  EXPECT_FALSE(intersects(frustum, box({0, 8, -5}, 1))) << "above";
  EXPECT_FALSE(intersects(frustum, box({0, -8, -5}, 1))) << "below";
  EXPECT_TRUE(intersects(frustum, box({5.5f, 0, -5}, 1))) << "straddles the right plane";
}

TEST(Frustum, NearPlaneCullsBoxesBetweenEyeAndNear) {
  const Frustum frustum = cameraAtOrigin();
  EXPECT_FALSE(intersects(frustum, box({0, 0, -0.05f}, 0.01f))) << "closer than near = 0.1";
  EXPECT_TRUE(intersects(frustum, box({0, 0, -0.1f}, 0.01f))) << "touches the near plane";
}

TEST(Frustum, InfiniteFarPlaneKeepsVeryDistantBoxes) {
  const Frustum frustum = cameraAtOrigin();
  EXPECT_TRUE(intersects(frustum, box({0, 0, -1e7f}, 1)));
  EXPECT_TRUE(intersects(frustum, box({0, 0, -1e30f}, 1e20f)));
  // The degenerate far plane has a zero normal and a positive offset: never NaN.
  for (const glm::vec4& plane : frustum.planes)
    for (int i = 0; i < 4; ++i) EXPECT_TRUE(std::isfinite(plane[i]));
}

TEST(Frustum, EmptyAndNonFiniteBoxesAreCulled) {
  const Frustum frustum = cameraAtOrigin();
  EXPECT_FALSE(intersects(frustum, scene::Aabb{}));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(intersects(frustum, scene::Aabb{{nan, 0, -5}, {1, 1, -4}}));
}

TEST(Frustum, FollowsTheViewMatrix) {
  // Camera at (10, 0, 0) looking down +X.
  const glm::mat4 view = glm::lookAt(glm::vec3(10, 0, 0), glm::vec3(20, 0, 0), glm::vec3(0, 1, 0));
  const glm::mat4 projection =
      scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 3.0f, 16.0f / 9.0f, 0.05f);
  const Frustum frustum = frustumFromViewProjection(projection * view);
  EXPECT_TRUE(intersects(frustum, box({15, 0, 0}, 0.5f)));
  EXPECT_FALSE(intersects(frustum, box({5, 0, 0}, 0.5f)));
  EXPECT_FALSE(intersects(frustum, box({0, 0, -5}, 0.5f)));
}

TEST(Frustum, WorksForAConventionalProjectionToo) {
  // glm's zero-to-one perspective with a finite far plane at 100.
  const glm::mat4 projection =
      glm::perspectiveRH_ZO(std::numbers::pi_v<float> / 2.0f, 1.0f, 0.1f, 100.0f);
  const Frustum frustum = frustumFromViewProjection(projection);
  EXPECT_TRUE(intersects(frustum, box({0, 0, -50}, 1)));
  EXPECT_FALSE(intersects(frustum, box({0, 0, -200}, 1))) << "beyond the far plane";
}

}  // namespace
}  // namespace fovea::render
