#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/ecs/world.hpp"
#include "engine/scene/aabb.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

TEST(Aabb, StartsEmptyAndGrowsByPoints) {
  Aabb box;
  EXPECT_TRUE(box.isEmpty());
  box.extend(glm::vec3(1, 2, 3));
  box.extend(glm::vec3(-1, 0, 5));
  EXPECT_FALSE(box.isEmpty());
  EXPECT_EQ(box.min, glm::vec3(-1, 0, 3));
  EXPECT_EQ(box.max, glm::vec3(1, 2, 5));
}

TEST(Aabb, RotatedCubeGrowsBySqrtTwo) {
  const Aabb cube{glm::vec3(-1), glm::vec3(1)};
  const glm::mat4 m = glm::translate(glm::mat4(1), glm::vec3(10, 0, 0)) *
                      glm::rotate(glm::mat4(1), std::numbers::pi_v<float> / 4, glm::vec3(0, 0, 1));
  const Aabb r = cube.transformed(m);
  const float s = std::sqrt(2.0f);
  EXPECT_NEAR(r.min.x, 10 - s, 1e-5f);
  EXPECT_NEAR(r.max.x, 10 + s, 1e-5f);
  EXPECT_NEAR(r.min.y, -s, 1e-5f);
  EXPECT_NEAR(r.max.y, s, 1e-5f);
  EXPECT_NEAR(r.min.z, -1, 1e-5f);
  EXPECT_NEAR(r.max.z, 1, 1e-5f);
}

TEST(Aabb, EmptyStaysEmptyUnderTransform) {
  EXPECT_TRUE(Aabb{}.transformed(glm::mat4(2.0f)).isEmpty());
}

TEST(MeshRenderer, WorldBoundsFollowTheTransform) {
  ecs::World world;
  const ecs::Entity e = world.create();
  Transform& t = world.emplace<Transform>(e);
  t.translation = {1, 0, 0};
  t.scale = glm::vec3(2);
  MeshRenderer& r = world.emplace<MeshRenderer>(e);
  r.localBounds = Aabb{glm::vec3(0), glm::vec3(1)};
  updateWorldTransforms(world);
  updateWorldBounds(world);
  EXPECT_EQ(world.get<MeshRenderer>(e).worldBounds.min, glm::vec3(1, 0, 0));
  EXPECT_EQ(world.get<MeshRenderer>(e).worldBounds.max, glm::vec3(3, 2, 2));
}

}  // namespace
}  // namespace fovea::scene
