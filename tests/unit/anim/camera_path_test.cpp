#include "engine/anim/camera_path.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

using namespace fovea;
using anim::CameraPath;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

core::Result<CameraPath> make(std::vector<anim::CameraKeyframe> keys, anim::SpeedProfile speed = {},
                              anim::PathEnd end = anim::PathEnd::clamp) {
  return CameraPath::create("test", std::move(keys), speed, end);
}
anim::CameraKeyframe key(double t, glm::vec3 p, float yawRad = 0.0f) {
  return {t, p, glm::angleAxis(yawRad, glm::vec3(0, 1, 0))};
}
bool finite(const anim::CameraPose& pose) {
  const auto& p = pose.position;
  const auto& q = pose.orientation;
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(q.x) &&
         std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
void expectFiniteAlong(const CameraPath& camera) {
  for (int i = -10; i <= 110; ++i)
    EXPECT_TRUE(finite(camera.at(camera.startSec() + camera.durationSec() * i / 100.0))) << i;
}

}  // namespace

TEST(CameraPath, StraightLineByHand) {
  // 12 m in 6 s with ramps of 1/4: the cruise speed is 12/6 · 4/3 = 8/3 m/s;
  // halfway in time is halfway in distance; after the first ramp 12/6 = 2 m.
  auto made = make({key(0, {0, 0, 0}), key(6, {0, 0, -12})}, {0.25});
  ASSERT_TRUE(made) << made.error().message;
  EXPECT_NEAR(made->lengthM(), 12.0, 1e-6);
  EXPECT_NEAR(made->at(3.0).position.z, -6.0f, 1e-4f);
  EXPECT_NEAR(made->at(1.5).position.z, -2.0f, 1e-4f);
  EXPECT_EQ(made->at(-5.0).position, glm::vec3(0, 0, 0));
  EXPECT_NEAR(made->at(60.0).position.z, -12.0f, 1e-5f);
  const float dz = made->at(3.01).position.z - made->at(2.99).position.z;
  EXPECT_NEAR(-dz / 0.02f, 8.0f / 3.0f, 2e-2f);
}

TEST(CameraPath, CruiseSpeedVariesUnderOnePercent) {
  auto made = make({key(0, {0, 1.7f, 0}), key(4, {0.5f, 1.7f, -4}), key(7, {3, 2.5f, -6}),
                    key(12, {3.2f, 1.7f, -12}), key(16, {-2, 1.7f, -13})},
                   {0.2});
  ASSERT_TRUE(made);
  // Inside the cruise (x in [0.2, 0.8]) the speed is L / (T · 0.8) everywhere.
  const double expected = made->lengthM() / (16.0 * 0.8);
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double t = 16.0 * (0.21 + 0.58 * i / 200.0);
    const double h = 1e-3;
    const double speed = glm::distance(made->at(t + h).position, made->at(t).position) / h;
    worst = std::max(worst, std::abs(speed - expected) / expected);
  }
  EXPECT_LT(worst, 0.01);
}

TEST(CameraPath, OrientationSlerpsByTheEasedClock) {
  // Halfway (x = ½ → eased ½) a 170° turn about +Y is 85°: forward (−sin 85°, 0, −cos 85°).
  const float turn = kPi * 170.0f / 180.0f;
  auto made = make({key(0, {0, 0, 0}), key(2, {0, 0, -2}, turn)});
  ASSERT_TRUE(made);
  const glm::vec3 f = made->at(1.0).orientation * glm::vec3(0, 0, -1);
  EXPECT_NEAR(f.x, -std::sin(turn / 2), 1e-4f);
  EXPECT_NEAR(f.z, -std::cos(turn / 2), 1e-4f);
  // An exact half turn between keys stays finite all along.
  auto half = make({key(0, {0, 0, 0}), key(2, {0, 0, -2}, kPi)});
  ASSERT_TRUE(half);
  expectFiniteAlong(*half);
}

TEST(CameraPath, OneKeyIsAStillCamera) {
  auto made = make({key(3, {1, 2, 3}, 0.5f)});
  ASSERT_TRUE(made);
  EXPECT_DOUBLE_EQ(made->durationSec(), 0.0);
  EXPECT_EQ(made->at(0.0).position, glm::vec3(1, 2, 3));
  EXPECT_EQ(made->at(100.0).position, glm::vec3(1, 2, 3));
}

TEST(CameraPath, DuplicatedAndSubMillimetreKeys) {
  // Same time twice: the later key wins. 0.5 mm apart: one spline point,
  // but the turn on the spot still happens over its 2 s.
  auto made = make({key(0, {0, 0, 0}), key(0, {0, 0, 0}, 0.1f), key(2, {0.0005f, 0, 0}, kPi / 2),
                    key(4, {0, 0, -4}, kPi)});
  ASSERT_TRUE(made) << made.error().message;
  EXPECT_EQ(made->spline().points().size(), 2u);
  expectFiniteAlong(*made);
  EXPECT_NEAR(glm::angle(made->at(0.0).orientation), 0.1f, 1e-4f);
}

TEST(CameraPath, AllKeysInOnePlaceStillTurn) {
  auto made = make({key(0, {1, 1, 1}), key(1, {1, 1, 1}, kPi)}, {0.0});
  ASSERT_TRUE(made);
  EXPECT_DOUBLE_EQ(made->lengthM(), 0.0);
  EXPECT_NEAR(glm::angle(made->at(0.5).orientation), kPi / 2, 1e-4f);
  expectFiniteAlong(*made);
}

TEST(CameraPath, LoopWraps) {
  auto made = make({key(0, {0, 0, 0}), key(4, {4, 0, 0})}, {0.0}, anim::PathEnd::loop);
  ASSERT_TRUE(made);
  EXPECT_NEAR(made->at(5.0).position.x, 1.0f, 1e-4f);
}

TEST(CameraPath, RejectsBadKeys) {
  auto empty = make({});
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("no keyframes"), std::string::npos);
  auto backwards = make({key(2, {0, 0, 0}), key(1, {1, 0, 0})});
  ASSERT_FALSE(backwards);
  EXPECT_NE(backwards.error().message.find("keyframe 1"), std::string::npos);
  auto nan = make({key(0, {NAN, 0, 0})});
  EXPECT_FALSE(nan);
  anim::CameraKeyframe zero = key(0, {0, 0, 0});
  zero.orientation = glm::quat(0, 0, 0, 0);
  EXPECT_FALSE(make({zero}));
}

TEST(CameraPath, FindByName) {
  std::vector<CameraPath> paths;
  paths.push_back(*CameraPath::create("tour", {key(0, {0, 0, 0})}));
  EXPECT_TRUE(anim::findCameraPath(paths, "tour"));
  auto missing = anim::findCameraPath(paths, "orbit");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("\"tour\""), std::string::npos);
}
