// fovea-walk in a real X window (Xvfb): ~120 scripted frames at 320x180 —
// walk forward, ride the tour and come back, a minimised stretch, then one
// screenshot per AO mode, and the AO view with each estimator (E) — and checks that the screenshots
// exist, are not blank, change with the AO mode, leave the HUD out, and that GL reported no errors.
// And the HUD's area in a 960x540 window, compact and with every section open (FoveaWalkHud).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <tuple>
#include <vector>

#include "engine/image/image_file.hpp"
#include "tests/gpu/game/run_command.hpp"

namespace {

namespace fs = std::filesystem;

using fovea::test::runCommand;

double meanAbsoluteDifference(const fovea::image::Image8& a, const fovea::image::Image8& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    sum += std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
  return sum / static_cast<double>(a.pixels.size());
}

double lumaSpread(const fovea::image::Image8& image) {
  int lo = 255, hi = 0;
  for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
    const int luma = (image.pixels[i] + 2 * image.pixels[i + 1] + image.pixels[i + 2]) / 4;
    lo = std::min(lo, luma);
    hi = std::max(hi, luma);
  }
  return hi - lo;
}

TEST(FoveaWalk, ScriptedWindowWalksSwitchesAndTakesScreenshots) {
  const fs::path dir = fs::temp_directory_path() / ("fovea_walk_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path script = dir / "walk.script";
  std::ofstream(script) << "0 hold W\n"
                           "30 hold SHIFT\n"
                           "40 release SHIFT\n"
                           "40 release W\n"
                           "42 press 1      # the tour\n"
                           "60 press 2      # the orbit\n"
                           "75 press 0      # back to walking\n"
                           "78 minimise 5\n"
                           "84 hold J\n"
                           "90 release J\n"
                           "100 screenshot "
                        << (dir / "gaze.png").string() << "\n"
                        << "100 windowshot " << (dir / "window.png").string() << "\n"
                        << "101 press M     # multirate, with the default estimator (GTAO)\n"
                           "103 screenshot "
                        << (dir / "multirate.png").string() << "\n"
                        << "104 press M\n"
                           "106 screenshot "
                        << (dir / "off.png").string() << "\n"
                        << "107 press M\n"
                           "109 screenshot "
                        << (dir / "full.png").string() << "\n"
                        << "110 press V\n"
                           "111 screenshot "
                        << (dir / "ao.png").string() << "\n"
                        << "113 press E     # the hemisphere estimator\n"
                           "115 screenshot "
                        << (dir / "hemisphere.png").string() << "\n"
                        << "116 press T     # temporal accumulation on\n"
                           "118 press V     # the history-weight view after rate\n"
                           "120 press V\n"
                           "122 press V\n"
                           "124 press V\n"
                           "126 screenshot "
                        << (dir / "history.png").string() << "\n"
                        << "130 quit\n";
  int status = -1;
  const std::string output = runCommand(
      std::string(FOVEA_WALK_EXE) + " --width 320 --height 180 --gaze synthetic --no-vsync" +
          " --scene " + FOVEA_SOURCE_DIR + "/assets/scenes/cathedral.json --build-dir " +
          FOVEA_BUILD_DIR + " --script " + script.string(),
      status);
  std::printf("%s", output.c_str());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("camera: path \"tour\""), std::string::npos);
  EXPECT_NE(output.find("camera: path \"orbit\""), std::string::npos);
  EXPECT_NE(output.find("camera: walking"), std::string::npos);
  EXPECT_NE(output.find("5 skipped (0x0 framebuffer)"), std::string::npos);
  EXPECT_NE(output.find("GL errors 0"), std::string::npos);

  EXPECT_NE(output.find("multirate.png (ao multirate, gtao, view final)"), std::string::npos);
  EXPECT_NE(output.find("hemisphere.png (ao full, hemisphere, view ao)"), std::string::npos);
  EXPECT_NE(output.find("history.png (ao full temporal, hemisphere, view history)"),
            std::string::npos);
  fovea::image::Image8 shots[6];
  const char* names[6] = {"gaze.png", "off.png",        "full.png",
                          "ao.png",   "hemisphere.png", "multirate.png"};
  for (int i = 0; i < 6; ++i) {
    auto image = fovea::image::readImage8(dir / names[i]);
    ASSERT_TRUE(image) << names[i] << ": " << image.error().message;
    EXPECT_EQ(image->width, 320);
    EXPECT_EQ(image->height, 180);
    EXPECT_GT(lumaSpread(*image), 40.0) << names[i] << " looks blank";
    shots[i] = std::move(*image);
  }
  // The window has the HUD on it; the screenshot of the same frame does not.
  auto window = fovea::image::readImage8(dir / "window.png");
  ASSERT_TRUE(window) << window.error().message;
  EXPECT_GT(meanAbsoluteDifference(*window, shots[0]), 5.0);
  // AO darkens creases: off and full differ visibly; the AO view differs from the picture.
  EXPECT_GT(meanAbsoluteDifference(shots[1], shots[2]), 0.5);
  EXPECT_GT(meanAbsoluteDifference(shots[2], shots[3]), 5.0);
  // E switched the estimator: the AO view changes.
  EXPECT_GT(meanAbsoluteDifference(shots[3], shots[4]), 0.5);
  // The multi-rate AO darkens the creases as full AO does.
  EXPECT_GT(meanAbsoluteDifference(shots[1], shots[5]), 0.5);
  fs::remove_all(dir);
}

// The HUD's windows as a windowshot line reports them: "windowshot: PATH
// (with the HUD: 12.3 % of 960x540 (fovea-walk at 6,6 size 250x130, ...))".
struct ReportedHud {
  double percent = -1.0;
  struct Rect {
    int x, y, width, height;
  };
  std::vector<Rect> windows;
};

ReportedHud reportedHud(const std::string& output, const fs::path& shot) {
  ReportedHud hud;
  const std::string prefix = "windowshot: " + shot.string() + " (with the HUD: ";
  const std::size_t at = output.find(prefix);
  if (at == std::string::npos) return hud;
  const std::string line = output.substr(at, output.find('\n', at) - at);
  std::smatch match;
  if (std::regex_search(line, match, std::regex("HUD: ([0-9.]+) % of 960x540")))
    hud.percent = std::stod(match[1]);
  const std::regex window("([a-z-]+) at (-?[0-9]+),(-?[0-9]+) size ([0-9]+)x([0-9]+)");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), window);
       it != std::sregex_iterator(); ++it)
    hud.windows.push_back(
        {std::stoi((*it)[2]), std::stoi((*it)[3]), std::stoi((*it)[4]), std::stoi((*it)[5])});
  return hud;
}

// What the HUD changed: the pixels where the window (with the HUD) differs
// from the screenshot of the same frame (without it), their count and box.
struct ChangedPixels {
  long count = 0, outsideWindows = 0;
  int minX = 1 << 30, minY = 1 << 30, maxX = -1, maxY = -1;
  long boxArea() const { return maxX < 0 ? 0 : long(maxX - minX + 1) * (maxY - minY + 1); }
};

ChangedPixels changedPixels(const fovea::image::Image8& window, const fovea::image::Image8& frame,
                            const std::vector<ReportedHud::Rect>& windows) {
  ChangedPixels changed;
  for (int y = 0; y < window.height; ++y)
    for (int x = 0; x < window.width; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * window.width + x) * 4;
      if (std::equal(&window.pixels[i], &window.pixels[i] + 3, &frame.pixels[i])) continue;
      ++changed.count;
      changed.minX = std::min(changed.minX, x);
      changed.minY = std::min(changed.minY, y);
      changed.maxX = std::max(changed.maxX, x);
      changed.maxY = std::max(changed.maxY, y);
      bool inside = false;
      for (const auto& r : windows)
        inside = inside || (x >= r.x && x < r.x + r.width && y >= r.y && y < r.y + r.height);
      if (!inside) ++changed.outsideWindows;
    }
  return changed;
}

// The HUD in a 960 x 540 window: compact by default (at most a quarter of
// the window), every section open after F1, compact again after a second F1.
// The areas are measured twice: the ImGui windows' rectangles after real
// frames (the game's windowshot line) and the pixels the HUD changed.
TEST(FoveaWalkHud, CompactByDefaultAndEverySectionOneKeyAway) {
  const fs::path dir = fs::temp_directory_path() / ("fovea_walk_hud_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path script = dir / "hud.script";
  // ImGui sizes an auto-resizing window from the frame before (and hides
  // it in its first frame), so each shot comes two frames after the key.
  std::ofstream(script) << "2 screenshot " << (dir / "compact_frame.png").string() << "\n"
                        << "2 windowshot " << (dir / "compact.png").string() << "\n"
                        << "3 press F1\n"
                        << "5 screenshot " << (dir / "full_frame.png").string() << "\n"
                        << "5 windowshot " << (dir / "full.png").string() << "\n"
                        << "6 press F1\n"
                        << "8 windowshot " << (dir / "again.png").string() << "\n"
                        << "9 quit\n";
  int status = -1;
  const std::string output = runCommand(
      std::string(FOVEA_WALK_EXE) + " --width 960 --height 540 --gaze synthetic --no-vsync" +
          " --scene " + FOVEA_SOURCE_DIR + "/assets/scenes/cathedral.json --build-dir " +
          FOVEA_BUILD_DIR + " --script " + script.string(),
      status);
  std::printf("%s", output.c_str());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("GL errors 0"), std::string::npos);

  const ReportedHud compact = reportedHud(output, dir / "compact.png");
  const ReportedHud full = reportedHud(output, dir / "full.png");
  const ReportedHud again = reportedHud(output, dir / "again.png");
  ASSERT_EQ(compact.windows.size(), 1u) << output;
  ASSERT_EQ(full.windows.size(), 1u) << output;
  EXPECT_GT(compact.percent, 1.0);  // it is there
  EXPECT_LE(compact.percent, 25.0);
  EXPECT_GT(full.percent, compact.percent * 1.5) << "F1 did not open the sections";
  // (its width follows the numbers it shows)
  EXPECT_NEAR(again.percent, compact.percent, 1.0) << "the second F1 did not close them";
  std::printf("HUD in 960x540: compact %.1f %%, every section open %.1f %%\n", compact.percent,
              full.percent);

  // The pixels agree with the rectangles: nothing changed outside the
  // reported window, and what changed fills it.
  const auto load = [&](const char* name) {
    auto image = fovea::image::readImage8(dir / name);
    EXPECT_TRUE(image) << name << ": " << image.error().message;
    return image ? std::move(*image) : fovea::image::Image8{};
  };
  for (const auto& [shot, frame, hud] : {std::tuple{"compact.png", "compact_frame.png", &compact},
                                         std::tuple{"full.png", "full_frame.png", &full}}) {
    const fovea::image::Image8 window = load(shot), picture = load(frame);
    ASSERT_EQ(window.width, 960);
    ASSERT_EQ(window.height, 540);
    ASSERT_EQ(picture.width, 960);
    ASSERT_EQ(picture.height, 540);
    const ChangedPixels changed = changedPixels(window, picture, hud->windows);
    const auto& r = hud->windows[0];
    const double pixelPercent = 100.0 * static_cast<double>(changed.count) / (960.0 * 540.0);
    std::printf("%s: %ld pixels changed (%.1f %%), box %dx%d at %d,%d; reported %dx%d at %d,%d\n",
                shot, changed.count, pixelPercent, changed.maxX - changed.minX + 1,
                changed.maxY - changed.minY + 1, changed.minX, changed.minY, r.width, r.height, r.x,
                r.y);
    EXPECT_EQ(changed.outsideWindows, 0) << shot;
    EXPECT_GE(static_cast<double>(changed.boxArea()), 0.95 * r.width * r.height) << shot;
    EXPECT_LE(pixelPercent, hud->percent + 0.05) << shot;
    if (hud == &compact) {
      EXPECT_LE(pixelPercent, 25.0);
    }
  }
  fs::remove_all(dir);
}

}  // namespace
