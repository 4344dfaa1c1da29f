// World matrices follow the hierarchy; values worked out by hand.
#include <gtest/gtest.h>

#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/ecs/world.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

constexpr float halfPi = std::numbers::pi_v<float> / 2.0f;

void expectNear(const glm::vec3& actual, const glm::vec3& expected) {
  EXPECT_NEAR(actual.x, expected.x, 1e-5f);
  EXPECT_NEAR(actual.y, expected.y, 1e-5f);
  EXPECT_NEAR(actual.z, expected.z, 1e-5f);
}

glm::vec3 apply(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1)); }

TEST(Transform, LocalMatrixIsTranslateRotateScale) {
  Transform t;
  t.translation = {1, 2, 3};
  t.rotation = glm::angleAxis(halfPi, glm::vec3(0, 0, 1));
  t.scale = {2, 2, 2};
  // (1,0,0) scaled to (2,0,0), rotated 90° about Z to (0,2,0), moved to (1,4,3).
  expectNear(apply(t.localMatrix(), {1, 0, 0}), {1, 4, 3});
}

TEST(Transform, ThreeLevelHierarchyCreatedChildFirst) {
  ecs::World world;
  // Created in reverse so that creation order is not hierarchy order.
  const ecs::Entity grandchild = world.create();
  const ecs::Entity child = world.create();
  const ecs::Entity root = world.create();
  Transform& r = world.emplace<Transform>(root);
  r.translation = {1, 0, 0};
  r.rotation = glm::angleAxis(halfPi, glm::vec3(0, 0, 1));
  Transform& c = world.emplace<Transform>(child);
  c.translation = {1, 0, 0};
  c.scale = glm::vec3(2);
  c.parent = root;
  Transform& g = world.emplace<Transform>(grandchild);
  g.translation = {0, 0, 3};
  g.parent = child;

  updateWorldTransforms(world);
  // child origin: root rotates (1,0,0) to (0,1,0), then adds (1,0,0).
  expectNear(apply(world.get<Transform>(child).world, {0, 0, 0}), {1, 1, 0});
  // child x axis: scale 2, then rotated onto +Y.
  expectNear(glm::vec3(world.get<Transform>(child).world[0]), {0, 2, 0});
  // grandchild origin: (0,0,3) → child scale (0,0,6) + (1,0,0) = (1,0,6)
  //   → root rotation (0,1,6) + (1,0,0) = (1,1,6).
  expectNear(apply(world.get<Transform>(grandchild).world, {0, 0, 0}), {1, 1, 6});
}

TEST(Transform, DeadParentMakesARoot) {
  ecs::World world;
  const ecs::Entity parent = world.create();
  const ecs::Entity child = world.create();
  world.emplace<Transform>(parent).translation = {5, 0, 0};
  Transform& c = world.emplace<Transform>(child);
  c.translation = {0, 1, 0};
  c.parent = parent;
  world.destroy(parent);
  updateWorldTransforms(world);
  expectNear(apply(world.get<Transform>(child).world, {0, 0, 0}), {0, 1, 0});
}

TEST(Transform, ParentCycleDoesNotHangAndGivesFiniteMatrices) {
  ecs::World world;
  const ecs::Entity a = world.create();
  const ecs::Entity b = world.create();
  world.emplace<Transform>(a).parent = b;
  world.emplace<Transform>(b).parent = a;
  updateWorldTransforms(world);
  EXPECT_EQ(world.get<Transform>(a).world[3][3], 1.0f);
  EXPECT_EQ(world.get<Transform>(b).world[3][3], 1.0f);
}

TEST(Transform, DecomposeRecoversTrs) {
  const glm::mat4 m = glm::translate(glm::mat4(1), glm::vec3(1, 2, 3)) *
                      glm::rotate(glm::mat4(1), halfPi, glm::vec3(0, 1, 0)) *
                      glm::scale(glm::mat4(1), glm::vec3(1, 2, 3));
  Transform t;
  ASSERT_TRUE(decomposeTrs(m, t));
  expectNear(t.translation, {1, 2, 3});
  expectNear(t.scale, {1, 2, 3});
  // Rotation 90° about +Y maps +X to −Z.
  expectNear(t.rotation * glm::vec3(1, 0, 0), {0, 0, -1});
}

}  // namespace
}  // namespace fovea::scene
