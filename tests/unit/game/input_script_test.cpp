#include "game/input_script.hpp"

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
  EXPECT_TRUE(script.keyDown(fovea::gpu::Key::W));
  script.advance(1);
  EXPECT_FALSE(script.keyDown(fovea::gpu::Key::M));
  script.advance(2);
  EXPECT_TRUE(script.keyDown(fovea::gpu::Key::M));
  const auto due = script.advance(3);
  EXPECT_FALSE(script.keyDown(fovea::gpu::Key::M));
  EXPECT_FALSE(script.keyDown(fovea::gpu::Key::W));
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

TEST(InputScript, KeyNamesComeFromTheEngineTable) {
  using fovea::gpu::Key;
  EXPECT_EQ(fovea::gpu::keyFromName("SHIFT"), Key::LeftShift);
  EXPECT_EQ(fovea::gpu::keyFromName("LBRACKET"), Key::LeftBracket);
  EXPECT_EQ(fovea::gpu::keyFromName("5"), Key::Digit5);
  EXPECT_FALSE(fovea::gpu::keyFromName("6"));
  EXPECT_FALSE(fovea::gpu::keyFromName("w"));
  EXPECT_EQ(fovea::gpu::digitKey(7), Key::Digit7);
  const std::string names =
      "0 1 2 3 4 5 A B D DOWN E ESCAPE F1 F11 F9 G H I J K L LBRACKET LEFT M P RBRACKET RIGHT S "
      "SHIFT T TAB UP V W";
  EXPECT_EQ(fovea::gpu::keyNames(), names);
  auto badKey = parseInputScript("0 press Q\n", "t.script");
  ASSERT_FALSE(badKey);
  EXPECT_EQ(badKey.error().message, "t.script:1: unknown key \"Q\" (keys: " + names + ")");
  auto shift = parseInputScript("0 hold SHIFT\n", "t.script");
  ASSERT_TRUE(shift);
  EXPECT_EQ((*shift)[0].key, Key::LeftShift);
}

TEST(InputScript, RelativeShotPathsGoUnderOut) {
  EXPECT_EQ(scriptOutputPath("a.png", "shots"), std::filesystem::path("shots/a.png"));
  EXPECT_EQ(scriptOutputPath("sub/a.png", "/tmp/o"), std::filesystem::path("/tmp/o/sub/a.png"));
  EXPECT_EQ(scriptOutputPath("/abs/a.png", "shots"), std::filesystem::path("/abs/a.png"));
  EXPECT_EQ(scriptOutputPath("a.png", ""), std::filesystem::path("a.png"));
}
