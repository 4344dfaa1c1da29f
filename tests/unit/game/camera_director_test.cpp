#include "game/camera_director.hpp"

#include <gtest/gtest.h>

using namespace fovea;
using game::CameraDirector;

namespace {

std::vector<anim::CameraPath> onePath() {
  std::vector<anim::CameraPath> paths;
  paths.push_back(*anim::CameraPath::create(
      "line", {{0.0, {10, 0, 0}, glm::quat(1, 0, 0, 0)}, {4.0, {10, 0, -4}, glm::quat(1, 0, 0, 0)}},
      {0.0}));
  return paths;
}

}  // namespace

TEST(CameraDirector, SwitchBlendsFromTheShownPose) {
  const auto paths = onePath();
  CameraDirector director(paths, 1.0);
  const anim::CameraPose walker{{0, 0, 0}, glm::quat(1, 0, 0, 0)};
  EXPECT_EQ(director.pose(0.0, walker).position, walker.position);
  ASSERT_TRUE(director.select(1, 2.0, walker));
  EXPECT_EQ(director.mode(), 1);
  // Half a second in: the path is at (10, 0, −0.5); smoothstep(½) = ½.
  const auto mid = director.pose(2.5, walker);
  EXPECT_NEAR(mid.position.x, 5.0f, 1e-4f);
  EXPECT_NEAR(mid.position.z, -0.25f, 1e-4f);
  EXPECT_TRUE(director.blending(2.5));
  // After the blend: the path itself, 2 s in.
  EXPECT_NEAR(director.pose(4.0, walker).position.z, -2.0f, 1e-4f);
  EXPECT_FALSE(director.blending(4.0));
}

TEST(CameraDirector, UnknownOrSameModeIsIgnored) {
  const auto paths = onePath();
  CameraDirector director(paths);
  EXPECT_FALSE(director.select(0, 0.0, {}));
  EXPECT_FALSE(director.select(2, 0.0, {}));
  EXPECT_FALSE(director.select(-1, 0.0, {}));
  EXPECT_EQ(director.describe(), "walking");
  director.select(1, 0.0, {});
  EXPECT_EQ(director.describe(), "path \"line\"");
}

TEST(CameraDirector, StartingOnAPathShowsItsFirstPose) {
  // What `fovea-walk --camera NAME` does: a cut at t = 0, no blend.
  const auto paths = onePath();
  CameraDirector director(paths);
  ASSERT_TRUE(director.cut(1, 0.0));
  EXPECT_FALSE(director.blending(0.0));
  EXPECT_FALSE(director.cut(7, 0.0));
  EXPECT_EQ(director.pose(0.0, {}).position, glm::vec3(10, 0, 0));
  EXPECT_NEAR(director.pose(0.5, {}).position.z, -0.5f, 1e-4f);
}
