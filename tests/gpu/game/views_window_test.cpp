// fovea-walk in a real X window (Xvfb) with an Open Gaze tracker on
// loopback (`fovea fake-tracker`) that goes away mid-run: V through every
// debug view while the tracker streams, then again after this test has
// killed it (the gaze lost, the node at its full-quality fallback), and
// the ROI view of a tracker that was never there. Every view renders, the
// game runs to its `quit` with exit 0, the screenshots and window shots are
// written, the fallback's views say what they show. Issue "fovea-walk quits
// when the ROI view meets a full-quality frame".
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>

#include "engine/image/image_file.hpp"
#include "tests/gpu/game/run_command.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

using fovea::test::runCommand;

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// `fovea fake-tracker` on a free loopback port, its output in a file.
struct FakeTracker {
  pid_t pid = -1;
  int port = -1;
  ~FakeTracker() { stop(); }
  void stop() {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    ::waitpid(pid, nullptr, 0);
    pid = -1;
  }
};

bool startFakeTracker(const fs::path& log, FakeTracker& tracker) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string exe = FOVEA_EXE;
  std::array<std::string, 8> args{exe, "fake-tracker", "--protocol", "opengaze", "--port",
                                  "0", "--seconds",    "600"};
  std::array<char*, 9> argv{};
  for (std::size_t i = 0; i < args.size(); ++i) argv[i] = args[i].data();
  const int spawned =
      posix_spawn(&tracker.pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return false;
  const std::regex bound("127\\.0\\.0\\.1:([0-9]+)");
  for (int i = 0; i < 1000; ++i) {  // up to 10 s for its first line
    std::smatch match;
    const std::string text = readFile(log);
    if (std::regex_search(text, match, bound)) {
      tracker.port = std::stoi(match[1]);
      return true;
    }
    std::this_thread::sleep_for(10ms);
  }
  return false;
}

// One pass of V through every view from `frame` (final -> ao -> roi ->
// samples -> rate -> history -> final), a screenshot of each.
// `dir` empty: relative paths (under --out).
std::string viewPass(int frame, const fs::path& dir, const std::string& tag) {
  std::ostringstream s;
  for (const char* view : {"ao", "roi", "samples", "rate", "history"}) {
    s << frame << " press V\n"
      << frame + 2 << " screenshot " << (dir / (tag + "_" + view + ".png")).string() << "\n";
    frame += 3;
  }
  s << frame << " windowshot " << (dir / (tag + "_window.png")).string() << "\n"
    << frame << " press V\n";
  return s.str();
}

std::string walk(const fs::path& script, const std::string& gaze, int& status,
                 const std::string& more = "") {
  return runCommand(std::string(FOVEA_WALK_EXE) + " --width 320 --height 180 --gaze " + gaze +
                        more + " --no-vsync --scene " + FOVEA_SOURCE_DIR +
                        "/assets/scenes/cathedral.json" + " --build-dir " + FOVEA_BUILD_DIR +
                        " --script " + script.string(),
                    status);
}

void expectShots(const fs::path& dir, const std::string& tag, int width, int height) {
  for (const char* view : {"ao", "roi", "samples", "rate", "history", "window"}) {
    auto image = fovea::image::readImage8(dir / (tag + "_" + view + ".png"));
    ASSERT_TRUE(image) << tag << " " << view << ": " << image.error().message;
    EXPECT_EQ(image->width, width);
    EXPECT_EQ(image->height, height);
  }
}

TEST(FoveaWalkViews, EveryViewSurvivesATrackerThatGoesAway) {
  const fs::path dir = fs::temp_directory_path() / ("fovea_walk_views_" + std::to_string(getpid()));
  fs::create_directories(dir);
  FakeTracker tracker;
  ASSERT_TRUE(startFakeTracker(dir / "tracker.log", tracker)) << readFile(dir / "tracker.log");
  // Pass 1 while the tracker streams; this test kills it once pass 1's last
  // screenshot is on disk; pass 2 comes about 160 frames (5 s of the script's
  // clock, far past the 0.5 s after which a lost gaze falls back) later.
  const fs::path script = dir / "views.script";
  std::ofstream(script) << viewPass(60, dir, "streaming") << viewPass(240, dir, "gone")
                        << "262 quit\n";
  std::atomic<bool> done = false;
  std::thread killer([&] {
    while (!done && !fs::exists(dir / "streaming_history.png")) std::this_thread::sleep_for(5ms);
    tracker.stop();
  });
  int status = -1;
  const std::string output =
      walk(script, "opengaze:127.0.0.1:" + std::to_string(tracker.port), status);
  done = true;
  killer.join();
  std::printf("%s", output.c_str());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find("GL errors 0"), std::string::npos);
  // While it streamed the frames were gaze-dependent; after, full quality.
  EXPECT_NE(output.find("streaming_roi.png (ao gaze"), std::string::npos) << output;
  EXPECT_NE(output.find("gone_roi.png (ao full"), std::string::npos) << output;
  EXPECT_NE(output.find("view roi: no usable gaze, full quality: n = "), std::string::npos);
  EXPECT_NE(output.find("view history: temporal accumulation off"), std::string::npos);
  expectShots(dir, "streaming", 320, 180);
  expectShots(dir, "gone", 320, 180);
  // The ROI of the full-quality frame is the whole frame: white at the top
  // right, away from the label (bottom left).
  auto roi = fovea::image::readImage8(dir / "gone_roi.png");
  ASSERT_TRUE(roi);
  EXPECT_EQ(roi->pixels[(static_cast<std::size_t>(roi->width) - 1) * 4], 255);
  fs::remove_all(dir);
}

// The issue's own case: a tracker that is not there (nothing listens on
// the discard port), so the gaze is lost from the first frame. The script's
// relative shot paths go under --out.
TEST(FoveaWalkViews, EveryViewSurvivesATrackerThatIsNotThere) {
  const fs::path dir = fs::temp_directory_path() / ("fovea_walk_none_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path script = dir / "views.script";
  std::ofstream(script) << viewPass(20, {}, "none") << "40 quit\n";
  int status = -1;
  const std::string output =
      walk(script, "opengaze:127.0.0.1:9", status, " --out " + (dir / "out").string());
  std::printf("%s", output.c_str());
  ASSERT_EQ(status, 0) << output;
  EXPECT_NE(output.find((dir / "out" / "none_roi.png").string() + " (ao full"), std::string::npos)
      << output;
  expectShots(dir / "out", "none", 320, 180);
  EXPECT_FALSE(fs::exists("none_roi.png")) << "written into the current folder, not --out";
  fs::remove_all(dir);
}

}  // namespace
