// `fovea gaze --device DEVICE --seconds T [--width W --height H]`: runs a gaze
// device and the filters at 60 Hz and prints the filtered gaze, one line a
// frame (`time_s x_px y_px state`), then the fixation/saccade counts and drops.
//
// --record FILE keeps the device's samples in memory and writes the trace
// once, atomically (core::writeFileAtomic), when the run ends: after
// --seconds, or at the first Ctrl-C or SIGTERM (exit 130 once saved). A
// kill -9 leaves FILE as it was (the previous recording, or no file); if it
// lands during the write, a stray FILE.tmp-PID may stay, which the next
// write of FILE removes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "engine/core/clock.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/device_spec.hpp"
#include "engine/gaze/gaze_tracker.hpp"
#include "engine/gaze/trace_device.hpp"
#include "tools/bench/progress.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;

struct Options {
  std::string device = "synthetic";
  double seconds = 5.0;
  int width = 1280, height = 720;
  double rate = 250.0;
  std::string display = "paper";
  std::optional<std::string> record;
  bool oneEuro = false;
};

int runGaze(const Options& o) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each frame's line reaches a pipe as it happens
  tools::installInterruptHandler();          // before the first line: a SIGTERM after it saves
  auto display = foveation::DisplayGeometry::parse(o.display, {o.width, o.height}, "--display");
  if (!display) return cli::reportError("gaze", display.error());
  auto spec = gaze::parseGazeDeviceSpec(o.device);
  if (!spec) return cli::reportError("gaze", spec.error());

  gaze::GazeDeviceContext context;
  context.display = *display;
  context.synthetic.rateHz = o.rate;
  auto device = gaze::openGazeDevice(*spec, context);
  if (!device) return cli::reportError("gaze", device.error());
  const double startSec = core::steadySeconds();
  gaze::TraceRecorder* recorder = nullptr;
  if (o.record) {
    auto wrapped = std::make_unique<gaze::TraceRecorder>(std::move(*device), *display, startSec);
    recorder = wrapped.get();
    *device = std::move(wrapped);
  }
  gaze::GazeFilterSettings settings;
  settings.oneEuro = o.oneEuro;
  gaze::GazeTracker tracker(std::move(*device), *display, settings);

  std::printf("# %s, display %s, filter: pooling since state change%s, I-VT %.0f deg/s\n",
              tracker.device().describe().c_str(), foveation::describe(*display).c_str(),
              o.oneEuro ? " + 1-euro" : "", settings.ivt.thresholdDegPerSec);
  std::printf("# time_s x_px y_px state\n");
  const double frames = std::floor(o.seconds * 60.0);  // --seconds may be infinite
  for (double frame = 1; frame <= frames && !tools::interrupted(); ++frame) {
    const double frameSec = startSec + frame / 60.0;
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(frameSec))));
    tracker.update(frameSec);
    const gaze::Gaze& g = tracker.gaze();
    std::printf("%.3f %.1f %.1f %s\n", frameSec - startSec, g.positionPx.x, g.positionPx.y,
                gaze::gazeStateName(g.state));
  }
  const auto stats = tracker.stats();
  std::printf("fixations %llu saccades %llu lost %llu\n",
              static_cast<unsigned long long>(stats.filter.fixations),
              static_cast<unsigned long long>(stats.filter.saccades),
              static_cast<unsigned long long>(stats.filter.losses));
  std::printf("samples %llu dropped %llu malformed %llu reconnects %llu longest_poll_ms %.3f\n",
              static_cast<unsigned long long>(stats.filter.samples),
              static_cast<unsigned long long>(stats.device.dropped),
              static_cast<unsigned long long>(stats.device.malformed),
              static_cast<unsigned long long>(stats.device.reconnects), stats.longestPollMs);
  if (recorder) {
    if (auto saved = recorder->save(*o.record); !saved)
      return cli::reportError("gaze", saved.error());
    std::printf("recorded %zu samples to %s\n", recorder->trace().samples.size(),
                o.record->c_str());
  }
  if (tools::interrupted()) {
    std::printf("interrupted\n");
    return 130;
  }
  return 0;
}

cli::Run declareGaze(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--device", o->device, "the gaze device")
      ->type_name(
          "mouse|trace:FILE|synthetic[:SEED]|opengaze[:HOST:PORT]|pupil[:HOST:PORT[:SURFACE]]");
  cli::addPositiveNumber(app, "--seconds", o->seconds, std::numeric_limits<double>::infinity(),
                         "how long to run", "T");
  cli::addWholeNumber(app, "--width", o->width, 1, 1 << 20, "the render width the gaze is given in",
                      "W");
  cli::addWholeNumber(app, "--height", o->height, 1, 1 << 20,
                      "the render height the gaze is given in", "H");
  app.add_option("--display", o->display, "the display: paper, or its size and distance in cm")
      ->type_name("paper|W_CM,H_CM,D_CM");
  cli::addPositiveNumber(app, "--rate", o->rate, std::numeric_limits<double>::infinity(),
                         "the synthetic device's samples per second", "HZ");
  app.add_option("--record", o->record, "also write the device's samples as a gaze trace")
      ->type_name("FILE");
  app.add_flag("--one-euro", o->oneEuro, "add the 1-euro filter after pooling");
  return [o](const std::string&) { return runGaze(*o); };
}

const cli::Registration registration{"gaze", "print the filtered gaze of a device at 60 Hz",
                                     declareGaze};

}  // namespace
