#include "game/walk_options.hpp"

#include <filesystem>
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

TEST(WalkOptions, AoEstimatorRadiusAndIntensityParse) {
  auto parsed = parse({"--ao-estimator", "gtao", "--ao-radius", "0.8", "--ao-intensity", "2"});
  ASSERT_TRUE(parsed) << parsed.error().message;
  const ao::AoChoice& choice = parsed->options.aoChoice;
  EXPECT_EQ(choice.estimator, ao::AoEstimator::gtao);
  EXPECT_EQ(choice.radiusM, 0.8f);
  EXPECT_EQ(choice.intensity, 2.0f);
  auto none = parse({});
  ASSERT_TRUE(none) << none.error().message;
  EXPECT_FALSE(none->options.aoChoice.estimator || none->options.aoChoice.radiusM ||
               none->options.aoChoice.intensity);
}

TEST(WalkOptions, TheCommandLineOverridesTheSceneWhichOverridesTheDefaults) {
  auto parsed = parse({"--ao", "full", "--ao-intensity", "3"});
  ASSERT_TRUE(parsed) << parsed.error().message;
  const ao::AoChoice scene{.estimator = ao::AoEstimator::gtao, .radiusM = 1.25f, .intensity = 0.5f};
  const passes::GdSsaoSettings ao = walkAoSettings(parsed->options, scene);
  EXPECT_EQ(ao.mode, passes::AoMode::full);
  EXPECT_EQ(ao.estimator, ao::AoEstimator::gtao);  // the scene's
  EXPECT_EQ(ao.radiusM, 1.25f);                    // the scene's
  EXPECT_EQ(ao.intensity, 3.0f);                   // the command line's
  auto plain = parse({});
  ASSERT_TRUE(plain) << plain.error().message;
  const passes::GdSsaoSettings defaults = walkAoSettings(plain->options, {});
  EXPECT_EQ(defaults.mode, passes::AoMode::gaze);
  EXPECT_EQ(defaults.estimator, ao::defaultAoEstimator);
  EXPECT_EQ(defaults.radiusM, passes::GdSsaoSettings{}.radiusM);
  EXPECT_EQ(defaults.intensity, 1.0f);
}

TEST(WalkOptions, BadAoValuesSayWhatIsAllowed) {
  EXPECT_NE(errorOf({"--ao-estimator", "hbao"})
                .find("--ao-estimator: expected hemisphere or gtao, found \"hbao\""),
            std::string::npos);
  EXPECT_NE(errorOf({"--ao-radius", "-1"})
                .find("--ao-radius: expected a positive finite radius in metres, found \"-1\""),
            std::string::npos);
  EXPECT_NE(errorOf({"--ao-radius", "nan"}).find("found \"nan\""), std::string::npos);
  EXPECT_NE(errorOf({"--ao-intensity", "-0.5"})
                .find("--ao-intensity: expected a finite exponent >= 0 (1: the AO as estimated, "
                      "0: no AO), found \"-0.5\""),
            std::string::npos);
  EXPECT_NE(errorOf({"--ao-intensity", "nan"}).find("found \"nan\""), std::string::npos);
}

// --display over the scene's: the paper's panel, or W,H,D cm with the
// native resolution at the render size; a bad one is refused at parse time.
TEST(WalkOptions, DisplayOverridesTheScenesAndBadOnesAreRefused) {
  auto parsed = parse(headlessWith({"--display", "2,1.125,65"}));
  ASSERT_TRUE(parsed) << parsed.error().message;
  scene::SceneDisplay sceneDisplay;  // the paper's, at 1280 x 720 native
  auto display = walkDisplay(parsed->options, sceneDisplay, {128, 72});
  ASSERT_TRUE(display) << display.error().message;
  EXPECT_DOUBLE_EQ(display->widthCm, 2.0);
  EXPECT_DOUBLE_EQ(display->heightCm, 1.125);
  EXPECT_DOUBLE_EQ(display->viewingDistanceCm, 65.0);
  EXPECT_EQ(display->renderPx, glm::ivec2(128, 72));
  auto fromScene = walkDisplay(parse(kHeadless)->options, sceneDisplay, {128, 72});
  ASSERT_TRUE(fromScene);
  EXPECT_DOUBLE_EQ(fromScene->widthCm, 51.0);
  EXPECT_EQ(fromScene->renderPx, glm::ivec2(128, 72));
  EXPECT_EQ(errorOf({"--display", "51,28.5"}),
            "--display: expected \"paper\" or W_CM,H_CM,D_CM (e.g. 51,28.5,65), found \"51,28.5\" "
            "(see `fovea-walk --help`)");
  EXPECT_NE(errorOf({"--display", "0,1,65"}).find("--display"), std::string::npos);
}

TEST(WalkOptions, SoakDefaultsToTheIssuesRun) {
  auto parsed = parse({"--soak", "--out", "/tmp/x", "--build-dir", "/b"});
  ASSERT_TRUE(parsed) << parsed.error().message;
  const WalkOptions& o = parsed->options;
  EXPECT_TRUE(o.soak);
  EXPECT_TRUE(o.headless);
  EXPECT_EQ(o.frames, 10000);
  EXPECT_EQ(o.size, glm::ivec2(160, 90));
  EXPECT_EQ(o.soakBaseline, 1000);
  EXPECT_EQ(o.trackerEvery, 500);
  EXPECT_EQ(o.trackerExe, std::filesystem::path("/b/tools/fovea"));
  auto sized = parse(
      {"--soak", "--out", "/tmp/x", "--width", "320", "--frames", "500", "--soak-baseline", "250"});
  ASSERT_TRUE(sized) << sized.error().message;
  EXPECT_EQ(sized->options.size, glm::ivec2(320, 90));
}

TEST(WalkOptions, SoakRefusesWhatWouldMakeItsComparisonMeaningless) {
  auto refused = [](std::vector<std::string> more) {
    std::vector<std::string> args{"--soak", "--out", "/tmp/x"};
    args.insert(args.end(), more.begin(), more.end());
    return errorOf(args);
  };
  EXPECT_NE(refused({"--frames", "1100"}).find("--frames: the soak needs a multiple of 250"),
            std::string::npos);
  EXPECT_NE(refused({"--frames", "1000"}).find("above --soak-baseline 1000"), std::string::npos);
  EXPECT_NE(refused({"--soak-baseline", "900"}).find("--soak-baseline: expected a multiple of 250"),
            std::string::npos);
  EXPECT_NE(refused({"--gaze", "synthetic"}).find("leave out --gaze"), std::string::npos);
  EXPECT_NE(refused({"--camera", "tour"}).find("leave out --camera"), std::string::npos);
  EXPECT_NE(refused({"--still"}).find("--soak runs alone"), std::string::npos);
  EXPECT_NE(errorOf({"--soak"}).find("--soak needs --out DIR"), std::string::npos);
}
