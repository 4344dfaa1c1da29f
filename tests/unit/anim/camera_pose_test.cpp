#include "engine/anim/camera_pose.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using namespace fovea::anim;

namespace {
constexpr float kPi = std::numbers::pi_v<float>;
glm::vec3 forward(const glm::quat& q) { return q * glm::vec3(0, 0, -1); }
}  // namespace

TEST(ShortestSlerp, HalfOfANearHalfTurnGoesTheShortWay) {
  // 179° about +Y: halfway is 89.5°, and R_y(θ)·(0,0,−1) = (−sin θ, 0, −cos θ).
  const glm::quat a(1, 0, 0, 0);
  const float turn = kPi * 179.0f / 180.0f;
  const glm::vec3 f = forward(shortestSlerp(a, glm::angleAxis(turn, glm::vec3(0, 1, 0)), 0.5f));
  EXPECT_NEAR(f.x, -std::sin(turn / 2), 1e-5f);
  EXPECT_NEAR(f.z, -std::cos(turn / 2), 1e-5f);
}

TEST(ShortestSlerp, ExactHalfTurnPicksASideWithoutNaN) {
  // At exactly 180° both ways are as short; either is right, neither may be NaN.
  const glm::vec3 f =
      forward(shortestSlerp(glm::quat(1, 0, 0, 0), glm::angleAxis(kPi, glm::vec3(0, 1, 0)), 0.5f));
  EXPECT_NEAR(std::abs(f.x), 1.0f, 1e-5f);
  EXPECT_NEAR(f.z, 0.0f, 1e-5f);
}

TEST(ShortestSlerp, TakesTheShortWayForNegatedQuaternions) {
  const glm::quat a = glm::angleAxis(0.2f, glm::vec3(0, 1, 0));
  const glm::quat b = -glm::angleAxis(0.4f, glm::vec3(0, 1, 0));  // same rotation as +q
  const glm::quat mid = shortestSlerp(a, b, 0.5f);
  EXPECT_NEAR(glm::angle(mid), 0.3f, 1e-4f);
}

TEST(ShortestSlerp, EqualAndClampedInputs) {
  const glm::quat a = glm::angleAxis(1.0f, glm::normalize(glm::vec3(1, 1, 0)));
  const glm::quat same = shortestSlerp(a, a, 0.3f);
  EXPECT_NEAR(glm::dot(same, a), 1.0f, 1e-6f);
  const glm::quat b = glm::angleAxis(-1.0f, glm::vec3(0, 0, 1));
  EXPECT_NEAR(std::abs(glm::dot(shortestSlerp(a, b, 7.0f), b)), 1.0f, 1e-6f);
}

TEST(BlendPoses, MidpointAndEnds) {
  const CameraPose from{{0, 0, 0}, glm::quat(1, 0, 0, 0)};
  const CameraPose to{{10, 0, 0}, glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0))};
  EXPECT_EQ(blendPoses(from, to, 0.0f).position, from.position);
  EXPECT_EQ(blendPoses(from, to, 1.0f).position, to.position);
  const CameraPose mid = blendPoses(from, to, 0.5f);  // smoothstep(½) = ½
  EXPECT_NEAR(mid.position.x, 5.0f, 1e-5f);
  EXPECT_NEAR(glm::angle(mid.orientation), kPi / 4, 1e-4f);
  // smoothstep(¼) = 3/16 − 2/64 = 5/32.
  EXPECT_NEAR(blendPoses(from, to, 0.25f).position.x, 10.0f * 5.0f / 32.0f, 1e-5f);
}

TEST(CameraPoseWorld, TranslatesAndRotates) {
  const CameraPose pose{{1, 2, 3}, glm::angleAxis(kPi / 2, glm::vec3(0, 1, 0))};
  const glm::vec4 ahead = pose.world() * glm::vec4(0, 0, -1, 1);
  EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);  // 1 + (−1)
  EXPECT_NEAR(ahead.y, 2.0f, 1e-5f);
  EXPECT_NEAR(ahead.z, 3.0f, 1e-5f);
}
