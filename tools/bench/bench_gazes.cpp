#include "tools/bench/bench_gazes.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>

#include "engine/gaze/gaze_tracker.hpp"
#include "engine/gaze/synthetic_observer.hpp"
#include "engine/gaze/trace_device.hpp"
#include "tools/option_text.hpp"

namespace fovea::tools {
namespace {

constexpr std::string_view kTracePrefix = "trace:";
constexpr std::string_view kObserver = "observer";
constexpr double kSequenceHz = 30.0;  // the observer sequence's frame rate

// A file stem as part of file names: anything but letters, digits, - and _ becomes _.
std::string safeName(const std::string& text) {
  std::string name = text;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return name;
}

}  // namespace

core::Result<std::vector<GazeChoice>> readGazeChoices(const std::string& text) {
  std::vector<GazeChoice> choices;
  for (const auto& item : cli::splitList(text)) {
    if (item == "center" || item == "corners") {
      choices.push_back({item, std::nullopt, std::nullopt});
    } else if (item.starts_with(kTracePrefix) && item.size() > kTracePrefix.size()) {
      const std::string file = item.substr(kTracePrefix.size());
      auto trace = gaze::readTraceFile(file);
      if (!trace) return core::prefixed(trace.error(), "--gaze: ");
      if (std::none_of(trace->samples.begin(), trace->samples.end(),
                       [](const gaze::TraceSample& s) { return s.valid; }))
        return core::fail("--gaze ", item, ": the trace holds no valid sample (",
                          trace->samples.size(), " samples), expected at least one");
      choices.push_back({item, std::move(*trace), std::nullopt});
    } else if (item == kObserver || item.starts_with(std::string(kObserver) + ":")) {
      std::uint64_t seed = 1;
      if (item != kObserver) {
        auto parsed = cli::parseWholeNumber(item.substr(kObserver.size() + 1), 0, 1 << 30);
        if (!parsed) return core::fail("--gaze ", item, ": the seed: ", parsed.error().message);
        seed = static_cast<std::uint64_t>(*parsed);
      }
      choices.push_back({"observer:" + std::to_string(seed), std::nullopt, seed});
    } else {
      return core::fail(
          "--gaze: expected center, corners, trace:FILE or observer[:SEED] (comma-separated), "
          "found \"",
          item, "\"");
    }
  }
  if (choices.empty()) return core::fail("--gaze: no gaze given");
  return choices;
}

std::vector<foveation::FoveaGaze> replayGazeTrace(gaze::GazeTrace trace, const std::string& name,
                                                  const foveation::DisplayGeometry& display,
                                                  int frames) {
  const glm::dvec2 scale = glm::dvec2(display.renderPx) / glm::dvec2(trace.display.renderPx);
  for (auto& sample : trace.samples) sample.positionPx *= scale;
  const double first = trace.samples.front().timeSec, last = trace.samples.back().timeSec;

  // A virtual clock: the replay hands out the samples up to each frame's time.
  double now = first;
  gaze::GazeTracker tracker(std::make_unique<gaze::TraceReplayDevice>(
                                std::move(trace), name, [&now] { return now; }, 0.0),
                            display);
  std::vector<foveation::FoveaGaze> path;
  for (int f = 0; f < frames; ++f) {
    now = frames > 1 ? first + (last - first) * f / (frames - 1) : last;
    path.push_back(tracker.update(now));
  }
  return path;
}

gaze::GazeTrace observerTrace(std::uint64_t seed, const foveation::DisplayGeometry& display,
                              double seconds) {
  gaze::SyntheticObserverSettings settings;
  settings.seed = seed;
  gaze::SyntheticObserver observer(display, settings);
  gaze::GazeTrace trace{.display = display, .samples = {}};
  while (observer.nextTimeSec() <= seconds) {
    const gaze::GazeSample s = observer.next().sample;
    trace.samples.push_back({.timeSec = s.timeSec, .positionPx = s.positionPx, .valid = s.valid});
  }
  return trace;
}

std::vector<BenchGaze> placeGazes(const std::vector<GazeChoice>& choices,
                                  const foveation::DisplayGeometry& display, int frames) {
  std::vector<BenchGaze> gazes;
  const glm::dvec2 s(display.renderPx);
  for (const auto& choice : choices) {
    if (choice.observerSeed) {
      // frames − 1 intervals of 1/30 s: replayGazeTrace spreads the frames
      // evenly from the first sample (time 0) to the last.
      const double seconds = std::max(frames - 1, 1) / kSequenceHz;
      auto path = replayGazeTrace(observerTrace(*choice.observerSeed, display, seconds),
                                  choice.item, display, frames);
      const glm::dvec2 last = path.back().positionPx;
      gazes.push_back({"observer-" + std::to_string(*choice.observerSeed), last, std::move(path)});
    } else if (choice.trace) {
      const std::string file = choice.item.substr(kTracePrefix.size());
      auto path = replayGazeTrace(*choice.trace, file, display, frames);
      const glm::dvec2 last = path.back().positionPx;
      gazes.push_back({"trace-" + safeName(std::filesystem::path(file).stem().string()), last,
                       std::move(path)});
    } else if (choice.item == "center") {
      gazes.push_back({"center", s * 0.5, {}});
    } else {  // corners
      gazes.push_back({"corner-tl", {0.1 * s.x, 0.1 * s.y}, {}});
      gazes.push_back({"corner-tr", {0.9 * s.x, 0.1 * s.y}, {}});
      gazes.push_back({"corner-bl", {0.1 * s.x, 0.9 * s.y}, {}});
      gazes.push_back({"corner-br", {0.9 * s.x, 0.9 * s.y}, {}});
    }
  }
  return gazes;
}

}  // namespace fovea::tools
