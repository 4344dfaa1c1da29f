#include "game/soak_run.hpp"

#include <cmath>
#include <cstdio>
#include <set>

#include "engine/core/clock.hpp"
#include "engine/core/file.hpp"
#include "engine/gpu/gl.hpp"
#include "engine/gpu/live_objects.hpp"
#include "game/resident_memory.hpp"
#include "game/soak_report.hpp"
#include "game/soak_schedule.hpp"
#include "game/tour_stage.hpp"
#include "game/tracker_process.hpp"

namespace fovea::game {
namespace {

constexpr double kFrameSec = 1.0 / 30.0;  // the camera's and the scene's clock per frame

// The tracker stays dead this long: long enough for the gaze to be lost
// (0.1 s of silence) and the node to fall back, short of the next kill.
int trackerDownFrames(int every) { return std::max(1, std::min(30, every / 3)); }

// A moment on `path` `sec` after the run began, looping over its duration.
double onPath(const anim::CameraPath& path, double sec) {
  const double duration = path.durationSec();
  return path.startSec() + (duration > 0.0 ? std::fmod(sec, duration) : 0.0);
}

core::Result<SoakCheckpoint> checkpoint(int frame) {
  // The driver may release what was deleted only once its work is done.
  glFinish();
  auto rss = residentBytes();
  if (!rss) return std::unexpected(rss.error());
  return SoakCheckpoint{frame, *rss, gpu::liveGlObjects()};
}

}  // namespace

core::Result<void> runSoak(const WalkOptions& options) {
  TrackerProcess tracker(options.trackerExe);
  if (auto started = tracker.start(); !started) return started;
  WalkOptions stageOptions = options;
  stageOptions.gaze = "opengaze:127.0.0.1:" + std::to_string(tracker.port());
  auto stage = TourStage::open(stageOptions, GazeClock::steady);
  if (!stage) return std::unexpected(stage.error());
  TourStage& tour = **stage;
  const std::vector<anim::CameraPath>& paths = tour.scene().paths;
  graph::Executor executor(tour.contextInfo());
  if (auto uploaded = tour.renderer().uploadScene(tour.scene()); !uploaded) return uploaded;

  SoakFigures figures;
  figures.frames = options.frames;
  figures.cellCount = static_cast<int>(allAoCells().size());
  figures.trackerEvery = options.trackerEvery;
  figures.trackerDownFrames = trackerDownFrames(options.trackerEvery);
  std::string pathNames;
  for (const anim::CameraPath& path : paths)
    pathNames += (pathNames.empty() ? "\"" : ", \"") + path.name() + "\"";
  figures.setup = core::concat(options.frames, " frames at ", options.size.x, "x", options.size.y,
                               ", scene \"", tour.scene().name, "\", camera paths ", pathNames,
                               ", gaze ", tour.gaze().describe(), " (fovea fake-tracker)");
  std::printf("soak: %s\n", figures.setup.c_str());

  std::set<int> cellsSeen;
  int lastKill = -1;
  bool awaitingGaze = false;
  const core::Stopwatch wall;
  for (int i = 0; i < options.frames; ++i) {
    if (i > 0 && i % options.trackerEvery == 0) {
      tracker.kill();
      ++figures.trackerKills;
      lastKill = i;
      awaitingGaze = false;
    }
    if (!tracker.running() && lastKill >= 0 && i == lastKill + figures.trackerDownFrames) {
      if (auto started = tracker.start(); !started)
        return core::fail("frame ", i, ": ", started.error().message);
      awaitingGaze = true;
    }

    const SoakFrame plan = soakFrameAt(i, static_cast<int>(paths.size()));
    const anim::CameraPath& path = paths[static_cast<std::size_t>(plan.pathIndex)];
    const double sec = i * kFrameSec;
    const double pathSec = plan.held ? path.startSec() : onPath(path, sec);
    const TourFrameTimes times{.gazeSec = sec, .cameraSec = pathSec, .sceneSec = pathSec};
    passes::DeferredFrameSettings settings;
    settings.gaze = tour.advance(times);
    settings.display = tour.display();
    settings.ao = applyAoCell(tour.ao(), plan.cell);
    auto frame =
        tour.renderer().render(tour.scene(), tour.viewOn(path, pathSec), settings, executor);
    if (!frame)
      return core::fail("frame ", i, " (", describeAoCell(plan.cell), "): ", frame.error().message);
    executor.timer().takeFinished();  // the timings are not judged; keep none
    if (settings.gaze.valid) {
      ++figures.framesWithGaze;
      if (awaitingGaze) ++figures.restartsWithGazeBack;
      awaitingGaze = false;
    }
    if (plan.cellIndex >= 0 && i < options.soakBaseline) cellsSeen.insert(plan.cellIndex);

    const int done = i + 1;
    if (done % kSoakCycleFrames != 0) continue;
    auto measured = checkpoint(done);
    if (!measured) return std::unexpected(measured.error());
    std::printf("soak: frame %d: resident %.3f MB, live GL %s\n", done, measured->rssBytes / 1e6,
                gpu::describe(measured->live).c_str());
    std::fflush(stdout);
    if (done == options.soakBaseline) figures.baseline = *measured;
    if (done > options.soakBaseline &&
        measured->rssBytes >= figures.highestRssAfterBaseline.rssBytes)
      figures.highestRssAfterBaseline = *measured;
    if (done == options.frames) figures.end = *measured;
  }
  tracker.kill();
  figures.wallSec = wall.elapsedSec();
  figures.trackerStarts = tracker.starts();
  figures.cellsBeforeBaseline = static_cast<int>(cellsSeen.size());
  const gaze::GazeDeviceStats device = tour.gaze().deviceStats();
  figures.deviceReconnects = device.reconnects;
  figures.deviceSamples = device.samples;

  const SoakVerdict verdict = judgeSoak(figures);
  const std::string report = describeSoak(figures, verdict);
  std::printf("%s", report.c_str());
  if (auto written = core::writeFileAtomic(options.out / "soak.txt", report); !written)
    return written;
  std::printf("wrote %s\n", (options.out / "soak.txt").string().c_str());
  if (!verdict.pass) return core::fail("soak: FAIL (", verdict.failures.front(), ")");
  return {};
}

}  // namespace fovea::game
