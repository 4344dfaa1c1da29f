// `fovea gaze --device DEVICE --seconds T [--width W --height H]`: runs a gaze
// device and the filters at 60 Hz and prints the filtered gaze, one line a
// frame (`time_s x_px y_px state`), then the fixation/saccade counts and drops.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "engine/core/clock.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/device_spec.hpp"
#include "engine/gaze/gaze_tracker.hpp"
#include "engine/gaze/trace_device.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;

core::Result<double> positiveNumber(const std::string& text, const char* option) {
  try {
    size_t used = 0;
    const double value = std::stod(text, &used);
    if (used == text.size() && value > 0.0 && std::isfinite(value)) return value;
  } catch (const std::exception&) {
  }
  return core::fail("--", option, ": expected a positive number, found \"", text, "\"");
}

core::Result<int> positiveInt(const std::string& text, const char* option) {
  auto value = positiveNumber(text, option);
  if (!value || *value != double(int(*value)))
    return core::fail("--", option, ": expected a positive whole number, found \"", text, "\"");
  return int(*value);
}

int runGaze(const cli::Args& args) {
  const auto deviceText = args.valueOr("device", "synthetic");
  auto seconds = positiveNumber(args.valueOr("seconds", "5"), "seconds");
  auto width = positiveInt(args.valueOr("width", "1280"), "width");
  auto height = positiveInt(args.valueOr("height", "720"), "height");
  auto rate = positiveNumber(args.valueOr("rate", "250"), "rate");
  const auto displayText = args.valueOr("display", "paper");
  const auto record = args.value("record");
  const bool oneEuro = args.flag("one-euro");
  if (auto used = args.checkAllUsed(); !used) return cli::reportError("gaze", used.error());
  for (const auto* bad : {&seconds, &rate})
    if (!*bad) return cli::reportError("gaze", bad->error());
  for (const auto* bad : {&width, &height})
    if (!*bad) return cli::reportError("gaze", bad->error());
  auto display = foveation::DisplayGeometry::parse(displayText, {*width, *height}, "--display");
  if (!display) return cli::reportError("gaze", display.error());
  auto spec = gaze::parseGazeDeviceSpec(deviceText);
  if (!spec) return cli::reportError("gaze", spec.error());

  gaze::GazeDeviceContext context;
  context.display = *display;
  context.synthetic.rateHz = *rate;
  auto device = gaze::openGazeDevice(*spec, context);
  if (!device) return cli::reportError("gaze", device.error());
  const double startSec = core::steadySeconds();
  gaze::TraceRecorder* recorder = nullptr;
  if (record) {
    auto wrapped = std::make_unique<gaze::TraceRecorder>(std::move(*device), *display, startSec);
    recorder = wrapped.get();
    *device = std::move(wrapped);
  }
  gaze::GazeFilterSettings settings;
  settings.oneEuro = oneEuro;
  gaze::GazeTracker tracker(std::move(*device), *display, settings);

  std::printf("# %s, display %s, filter: pooling since state change%s, I-VT %.0f deg/s\n",
              tracker.device().describe().c_str(), foveation::describe(*display).c_str(),
              oneEuro ? " + 1-euro" : "", settings.ivt.thresholdDegPerSec);
  std::printf("# time_s x_px y_px state\n");
  const int frames = int(*seconds * 60.0);
  for (int frame = 1; frame <= frames; ++frame) {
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
    if (auto saved = recorder->save(*record); !saved)
      return cli::reportError("gaze", saved.error());
    std::printf("recorded %zu samples to %s\n", recorder->trace().samples.size(), record->c_str());
  }
  return 0;
}

const cli::Registration registration{
    "gaze",
    "print the filtered gaze of a device at 60 Hz: --device mouse|trace:FILE|synthetic[:SEED]|"
    "opengaze[:HOST:PORT]|pupil[:HOST:PORT[:SURFACE]] --seconds T [--width W --height H "
    "--display paper|W_CM,H_CM,D_CM --rate HZ --record FILE --one-euro]",
    runGaze,
    {"one-euro"}};

}  // namespace
