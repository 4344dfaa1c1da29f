// Reversed-Z infinite perspective: depth 1 at near, near/(-z) beyond, → 0.
#include <gtest/gtest.h>

#include <numbers>

#include "engine/scene/camera.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

glm::vec3 toNdc(const glm::mat4& projection, const glm::vec3& view) {
  const glm::vec4 clip = projection * glm::vec4(view, 1.0f);
  return glm::vec3(clip) / clip.w;
}

// 90° vertical field of view: tan(45°) = 1, so f = 1.
const glm::mat4 projection =
    reversedZInfinitePerspective(std::numbers::pi_v<float> / 2.0f, 2.0f, 0.1f);

TEST(Camera, NearPlaneHasDepthOne) { EXPECT_NEAR(toNdc(projection, {0, 0, -0.1f}).z, 1.0f, 1e-6f); }

TEST(Camera, TwiceTheNearDistanceHasDepthOneHalf) {
  EXPECT_NEAR(toNdc(projection, {0, 0, -0.2f}).z, 0.5f, 1e-6f);
}

TEST(Camera, FarAwayApproachesZero) {
  EXPECT_NEAR(toNdc(projection, {0, 0, -1000.0f}).z, 1e-4f, 1e-9f);
  // A point at infinity (w = 0 direction) lands exactly on depth 0.
  const glm::vec4 clip = projection * glm::vec4(0, 0, -1, 0);
  EXPECT_EQ(clip.z, 0.0f);
  EXPECT_EQ(clip.w, 1.0f);
}

TEST(Camera, FrustumEdgesMapToNdcEdges) {
  // At distance 1, f = 1 and aspect 2: x = ±2 and y = ±1 are the edges.
  const glm::vec3 corner = toNdc(projection, {2.0f, 1.0f, -1.0f});
  EXPECT_NEAR(corner.x, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 1.0f, 1e-6f);
  const glm::vec3 other = toNdc(projection, {-1.0f, -0.5f, -1.0f});
  EXPECT_NEAR(other.x, -0.5f, 1e-6f);
  EXPECT_NEAR(other.y, -0.5f, 1e-6f);
}

TEST(Camera, ComponentUsesItsOwnFovAndNear) {
  Camera camera;
  camera.verticalFovRad = std::numbers::pi_v<float> / 2.0f;
  camera.nearM = 0.1f;
  EXPECT_EQ(camera.projection(2.0f), projection);
}

TEST(Camera, ViewMatrixIsInverseOfWorld) {
  Transform t;
  t.translation = {0, 0, 5};
  t.world = t.localMatrix();
  // The camera sits at z = 5 looking down −Z: the origin is 5 in front of it.
  const glm::vec4 origin = viewMatrix(t) * glm::vec4(0, 0, 0, 1);
  EXPECT_NEAR(origin.z, -5.0f, 1e-6f);
}

}  // namespace
}  // namespace fovea::scene
