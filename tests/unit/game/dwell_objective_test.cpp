#include "game/dwell_objective.hpp"

#include <gtest/gtest.h>

using namespace fovea::game;

TEST(DwellObjective, LightsAfterTheDwellTime) {
  DwellObjective objective(2);  // 0.6 s within 40 px
  const std::vector<std::optional<glm::dvec2>> at = {glm::dvec2(100, 100), glm::dvec2(500, 100)};
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(objective.update(at, {110, 100}, true, 0.1).empty());
  const auto lit = objective.update(at, {110, 100}, true, 0.1);  // 0.6 s
  ASSERT_EQ(lit.size(), 1u);
  EXPECT_EQ(lit[0], 0u);
  EXPECT_EQ(objective.litCount(), 1u);
  EXPECT_FALSE(objective.complete());
}

TEST(DwellObjective, LookingAwayStartsAgain) {
  DwellObjective objective(1);
  const std::vector<std::optional<glm::dvec2>> at = {glm::dvec2(100, 100)};
  for (int i = 0; i < 5; ++i) objective.update(at, {100, 100}, true, 0.1);
  objective.update(at, {141, 100}, true, 0.1);  // 41 px away
  EXPECT_DOUBLE_EQ(objective.dwellOf(0), 0.0);
  objective.update(at, {100, 100}, false, 0.1);  // gaze lost counts as away
  EXPECT_DOUBLE_EQ(objective.dwellOf(0), 0.0);
  objective.update({std::nullopt}, {100, 100}, true, 0.1);  // behind the camera
  EXPECT_DOUBLE_EQ(objective.dwellOf(0), 0.0);
}

TEST(DwellObjective, OneLongFrameCannotLightACandle) {
  DwellObjective objective(1);
  const std::vector<std::optional<glm::dvec2>> at = {glm::dvec2(100, 100)};
  EXPECT_TRUE(objective.update(at, {100, 100}, true, 5.0).empty());  // clamped to 0.1 s
  EXPECT_TRUE(objective.update(at, {100, 100}, true, 0.0).empty());
  EXPECT_NEAR(objective.dwellOf(0), 0.1, 1e-12);
}

TEST(ProjectToWindow, CentreAndBehind) {
  // Identity view-projection: NDC = world; (0,0) is the window centre, +y up → row 0 at the top.
  const glm::mat4 identity(1.0f);
  EXPECT_EQ(*projectToWindow({0, 0, 0}, identity, {200, 100}), glm::dvec2(100, 50));
  EXPECT_EQ(*projectToWindow({1, 1, 0}, identity, {200, 100}), glm::dvec2(200, 0));
  EXPECT_FALSE(projectToWindow({2, 0, 0}, identity, {200, 100}));
  glm::mat4 flip(1.0f);
  flip[3][3] = -1.0f;  // w < 0: behind the camera
  EXPECT_FALSE(projectToWindow({0, 0, 0}, flip, {200, 100}));
}
