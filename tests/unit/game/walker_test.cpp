#include "game/walker.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using namespace fovea::game;

namespace {

// Two triangles making an axis-aligned rectangle.
void quad(std::vector<Triangle>& out, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
  out.push_back({{a, b, c}});
  out.push_back({{a, c, d}});
}

// A 20 m floor at y 0; a zero-thickness wall across the way at z = −3; a
// 0.15 m step up from z = +3 on (a platform with its front face).
CollisionMesh room() {
  std::vector<Triangle> t;
  quad(t, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
  quad(t, {-10, 0, -3}, {10, 0, -3}, {10, 3, -3}, {-10, 3, -3});
  quad(t, {-10, 0.15f, 3}, {10, 0.15f, 3}, {10, 0.15f, 10}, {-10, 0.15f, 10});
  quad(t, {-10, 0, 3}, {10, 0, 3}, {10, 0.15f, 3}, {-10, 0.15f, 3});
  return CollisionMesh(t);
}

WalkInput forward() {
  WalkInput input;
  input.move.y = 1.0f;
  return input;
}

}  // namespace

TEST(Walker, WalksAtWalkingSpeed) {
  const CollisionMesh mesh = room();
  Walker walker({0, 0, 0}, 0.0f);  // yaw 0 looks down −Z
  for (int i = 0; i < 10; ++i) walker.update(forward(), 0.1, mesh);
  EXPECT_NEAR(walker.feet().z, -1.6f, 1e-4f);  // 1.6 m/s for 1 s
  EXPECT_NEAR(walker.feet().y, 0.0f, 1e-6f);
  EXPECT_TRUE(walker.grounded());
}

TEST(Walker, ZeroDtMovesNothing) {
  const CollisionMesh mesh = room();
  Walker walker({0, 0, 0}, 0.0f);
  walker.update(forward(), 0.0, mesh);
  EXPECT_EQ(walker.feet(), glm::vec3(0, 0, 0));
  walker.update(forward(), std::nan(""), mesh);
  EXPECT_EQ(walker.feet(), glm::vec3(0, 0, 0));
}

TEST(Walker, HugeDtIsClampedAndCannotTunnelThroughAWall) {
  const CollisionMesh mesh = room();
  Walker walker({0, 0, -2.5f}, 0.0f);
  WalkInput run = forward();
  run.run = true;
  walker.update(run, 5.0, mesh);  // clamped to 0.1 s: 0.4 m at run speed
  EXPECT_GT(walker.feet().z, -3.0f + 0.29f);
  for (int i = 0; i < 50; ++i) walker.update(run, 5.0, mesh);
  // Stopped a radius in front of the wall, never on the far side.
  EXPECT_NEAR(walker.feet().z, -3.0f + 0.3f, 1e-2f);
}

TEST(Walker, ClimbsAStep) {
  const CollisionMesh mesh = room();
  Walker walker({0, 0, 2}, std::numbers::pi_v<float>);  // yaw π looks down +Z
  for (int i = 0; i < 20; ++i) walker.update(forward(), 0.1, mesh);
  EXPECT_GT(walker.feet().z, 4.0f);
  EXPECT_NEAR(walker.feet().y, 0.15f, 1e-5f);
}

TEST(Walker, FallsUnderGravityOntoTheFloor) {
  const CollisionMesh mesh = room();
  Walker walker({0, 2, 0}, 0.0f);
  walker.update({}, 0.1, mesh);
  // One step of 0.1 s: v = −0.981 m/s, y = 2 − 0.0981.
  EXPECT_NEAR(walker.feet().y, 2.0f - 0.0981f, 1e-4f);
  EXPECT_FALSE(walker.grounded());
  for (int i = 0; i < 30; ++i) walker.update({}, 0.1, mesh);
  EXPECT_NEAR(walker.feet().y, 0.0f, 1e-6f);
  EXPECT_TRUE(walker.grounded());
}

TEST(Walker, StartingAgainstAWallIsPushedOut) {
  const CollisionMesh mesh = room();
  Walker walker({0, 0, -3.1f}, 0.0f);  // 0.1 m behind the wall: overlapping it
  ASSERT_TRUE(walker.penetrates(mesh));
  ASSERT_TRUE(walker.settle(mesh));
  EXPECT_FALSE(walker.penetrates(mesh));
  EXPECT_NEAR(std::abs(walker.feet().z + 3.0f), 0.3f, 1e-2f);
}

TEST(Walker, StartingInsideAThinPillarIsPushedOut) {
  // A closed 0.2 m square pillar, 3 m tall, around the start.
  std::vector<Triangle> t;
  for (float x : {-0.1f, 0.1f}) quad(t, {x, 0, -0.1f}, {x, 0, 0.1f}, {x, 3, 0.1f}, {x, 3, -0.1f});
  for (float z : {-0.1f, 0.1f}) quad(t, {-0.1f, 0, z}, {0.1f, 0, z}, {0.1f, 3, z}, {-0.1f, 3, z});
  quad(t, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
  const CollisionMesh mesh(t);
  Walker walker({0, 0, 0}, 0.0f);
  ASSERT_TRUE(walker.settle(mesh));
  EXPECT_FALSE(walker.penetrates(mesh));
  EXPECT_LE(glm::length(walker.feet()), 0.6f + 1e-4f);
}

TEST(Walker, StartingWhereTheCapsuleCannotFitIsAClearError) {
  // A corridor 0.5 m wide for a capsule 0.6 m wide: every push off one
  // wall runs into the other.
  std::vector<Triangle> t;
  for (float x : {-0.25f, 0.25f}) quad(t, {x, 0, -10}, {x, 0, 10}, {x, 3, 10}, {x, 3, -10});
  quad(t, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
  const CollisionMesh mesh(t);
  Walker walker({0, 0, 0}, 0.0f);
  const auto settled = walker.settle(mesh);
  ASSERT_FALSE(settled);
  EXPECT_NE(settled.error().message.find("(0, 0, 0) is inside the scene's geometry"),
            std::string::npos)
      << settled.error().message;
}

TEST(Walker, PoseLooksWhereTheYawSays) {
  Walker walker({1, 0, 2}, std::numbers::pi_v<float> / 2);  // yaw 90°: looks down −X
  const auto pose = walker.pose();
  EXPECT_NEAR(pose.position.y, 1.7f, 1e-6f);
  const glm::vec3 f = pose.orientation * glm::vec3(0, 0, -1);
  EXPECT_NEAR(f.x, -1.0f, 1e-5f);
  const Walker back = Walker::fromPose(pose);
  EXPECT_NEAR(back.yaw(), std::numbers::pi_v<float> / 2, 1e-5f);
  EXPECT_NEAR(back.feet().z, 2.0f, 1e-5f);
}
