#include "game/walk_options.hpp"

#include <string>
#include <vector>

#include <gtest/gtest.h>

using namespace fovea;
using namespace fovea::game;

namespace {

core::Result<WalkCommandLine> parse(std::vector<std::string> args) {
  args.insert(args.begin(), "fovea-walk");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return parseWalkCommandLine(static_cast<int>(argv.size()), argv.data());
}

std::string errorOf(std::vector<std::string> args) {
  auto parsed = parse(std::move(args));
  return parsed ? std::string("(parsed)") : parsed.error().message;
}

const std::vector<std::string> kHeadless = {"--headless", "--camera", "tour", "--out", "/tmp/x"};

std::vector<std::string> headlessWith(std::vector<std::string> more) {
  std::vector<std::string> args = kHeadless;
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

}  // namespace

TEST(WalkOptions, StillFlickerTourParses) {
  auto parsed = parse(headlessWith({"--still", "--flicker", "--fps", "60", "--frames", "8"}));
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_TRUE(parsed->options.stillCamera);
  EXPECT_TRUE(parsed->options.flicker);
  EXPECT_EQ(parsed->options.stillFps, 60.0);
  EXPECT_EQ(parsed->options.frames, 8);
  auto still = parse(headlessWith({"--still"}));
  ASSERT_TRUE(still) << still.error().message;
  EXPECT_EQ(still->options.stillFps, 30.0);
  EXPECT_FALSE(still->options.flicker);
}

TEST(WalkOptions, FlickerAndStillRulesNameWhatIsMissing) {
  EXPECT_NE(errorOf(headlessWith({"--flicker"}))
                .find("--flicker measures frame-to-frame change "
                      "with the camera still; add --still"),
            std::string::npos);
  EXPECT_NE(errorOf(headlessWith({"--still", "--flicker", "--frames", "1"}))
                .find("--flicker needs --frames N with N ≥ 2"),
            std::string::npos);
  EXPECT_NE(errorOf(headlessWith({"--fps", "60"})).find("--fps sets the still camera's frame rate"),
            std::string::npos);
  EXPECT_NE(errorOf({"--still"}).find("--still and --flicker belong to the headless tour"),
            std::string::npos);
  EXPECT_NE(errorOf(headlessWith({"--still", "--fps", "0"})).find("--fps"), std::string::npos);
}
