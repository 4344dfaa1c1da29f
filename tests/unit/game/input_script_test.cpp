#include "game/input_script.hpp"

#include <GLFW/glfw3.h>

#include <gtest/gtest.h>

using namespace fovea::game;

TEST(InputScript, HoldPressReleaseAndCommands) {
  auto commands = parseInputScript(
      "# walk then look\n0 hold W\n2 press M  # one frame\n3 release W\n3 screenshot a.png\n5 "
      "quit\n",
      "t.script");
  ASSERT_TRUE(commands) << commands.error().message;
  ASSERT_EQ(commands->size(), 5u);
  InputScript script(*commands);
  EXPECT_TRUE(script.advance(0).empty());
  EXPECT_TRUE(script.keyDown(GLFW_KEY_W));
  script.advance(1);
  EXPECT_FALSE(script.keyDown(GLFW_KEY_M));
  script.advance(2);
  EXPECT_TRUE(script.keyDown(GLFW_KEY_M));
  const auto due = script.advance(3);
  EXPECT_FALSE(script.keyDown(GLFW_KEY_M));
  EXPECT_FALSE(script.keyDown(GLFW_KEY_W));
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].argument, "a.png");
  const auto last = script.advance(10);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].kind, ScriptCommand::Kind::quit);
}

TEST(InputScript, ErrorsNameTheLine) {
  auto badKey = parseInputScript("0 hold W\n1 hold Q\n", "t.script");
  ASSERT_FALSE(badKey);
  EXPECT_NE(badKey.error().message.find("t.script:2: unknown key \"Q\""), std::string::npos);
  auto backwards = parseInputScript("5 hold W\n4 release W\n", "t.script");
  ASSERT_FALSE(backwards);
  EXPECT_NE(backwards.error().message.find("t.script:2"), std::string::npos);
  EXPECT_FALSE(parseInputScript("x hold W\n", "t"));
  EXPECT_FALSE(parseInputScript("1 jump\n", "t"));
  EXPECT_FALSE(parseInputScript("1 screenshot\n", "t"));
  EXPECT_FALSE(parseInputScript("1 quit now\n", "t"));
  EXPECT_FALSE(parseInputScript("1 minimise 0\n", "t"));
  auto minimise = parseInputScript("1 minimise 5\n", "t");
  ASSERT_TRUE(minimise);
  EXPECT_EQ((*minimise)[0].frames, 5);
}
