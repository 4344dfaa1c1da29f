// fovea-walk in a real X window (Xvfb): ~120 scripted frames at 320x180 —
// walk forward, ride the tour and come back, a minimised stretch, then one
// screenshot per AO mode, and the AO view with each estimator (E) — and checks that the screenshots
// exist, are not blank, change with the AO mode, leave the HUD out, and that GL reported no errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/image/image_file.hpp"

namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command, int& status) {
  std::string output;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return "popen failed";
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  status = pclose(pipe);
  return output;
}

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
                        << "101 press M\n"
                           "103 screenshot "
                        << (dir / "off.png").string() << "\n"
                        << "104 press M\n"
                           "106 screenshot "
                        << (dir / "full.png").string() << "\n"
                        << "107 press V\n"
                           "108 screenshot "
                        << (dir / "ao.png").string() << "\n"
                        << "110 press E     # the horizon-based estimator\n"
                           "112 screenshot "
                        << (dir / "hemisphere.png").string() << "\n"
                        << "120 quit\n";
  int status = -1;
  const std::string output =
      run(std::string(FOVEA_WALK_EXE) + " --width 320 --height 180 --gaze synthetic --no-vsync" +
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

  EXPECT_NE(output.find("hemisphere.png (ao full, hemisphere, view ao)"), std::string::npos);
  fovea::image::Image8 shots[5];
  const char* names[5] = {"gaze.png", "off.png", "full.png", "ao.png", "hemisphere.png"};
  for (int i = 0; i < 5; ++i) {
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
  fs::remove_all(dir);
}

}  // namespace
