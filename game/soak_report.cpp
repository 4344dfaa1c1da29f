#include "game/soak_report.hpp"

#include <cstdio>

#include "engine/core/result.hpp"

namespace fovea::game {
namespace {

std::string megabytes(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f MB", static_cast<double>(bytes) / 1e6);
  return text;
}

std::string signedMegabytes(std::int64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.3f MB", static_cast<double>(bytes) / 1e6);
  return text;
}

struct CountedKind {
  const char* name;
  std::int64_t gpu::LiveGlObjects::*count;
  bool judged;
};

constexpr CountedKind kKinds[] = {
    {"textures", &gpu::LiveGlObjects::textures, true},
    {"buffers", &gpu::LiveGlObjects::buffers, true},
    {"framebuffers", &gpu::LiveGlObjects::framebuffers, true},
    {"programs", &gpu::LiveGlObjects::programs, true},
    {"samplers", &gpu::LiveGlObjects::samplers, false},
    {"vertex arrays", &gpu::LiveGlObjects::vertexArrays, false},
};

std::string row(const std::string& name, const std::string& a, const std::string& b,
                const std::string& change) {
  char text[160];
  std::snprintf(text, sizeof text, "  %-22s %16s %16s %14s\n", name.c_str(), a.c_str(), b.c_str(),
                change.c_str());
  return text;
}

}  // namespace

SoakVerdict judgeSoak(const SoakFigures& f) {
  SoakVerdict verdict;
  auto fail = [&](std::string why) {
    verdict.pass = false;
    verdict.failures.push_back(std::move(why));
  };
  const std::int64_t growth =
      static_cast<std::int64_t>(f.end.rssBytes) - static_cast<std::int64_t>(f.baseline.rssBytes);
  if (growth > static_cast<std::int64_t>(kSoakRssGrowthLimitBytes))
    fail(core::concat("resident memory grew by ", signedMegabytes(growth), " from frame ",
                      f.baseline.frame, " (", megabytes(f.baseline.rssBytes), ") to frame ",
                      f.end.frame, " (", megabytes(f.end.rssBytes), "); the limit is +",
                      megabytes(kSoakRssGrowthLimitBytes)));
  for (const CountedKind& kind : kKinds) {
    const std::int64_t before = f.baseline.live.*kind.count;
    const std::int64_t after = f.end.live.*kind.count;
    if (kind.judged && before != after)
      fail(core::concat("live GL ", kind.name, ": ", before, " at frame ", f.baseline.frame, ", ",
                        after, " at frame ", f.end.frame, "; expected the same"));
  }
  if (f.cellsBeforeBaseline != f.cellCount)
    fail(core::concat("only ", f.cellsBeforeBaseline, " of the ", f.cellCount,
                      " AO cells were rendered before frame ", f.baseline.frame,
                      ", so shaders may still compile after it"));
  return verdict;
}

std::string describeSoak(const SoakFigures& f, const SoakVerdict& verdict) {
  std::string text = "fovea-walk soak: " + f.setup + "\n";
  text += core::concat("frames: ", f.frames, "; AO cells rendered before frame ", f.baseline.frame,
                       ": ", f.cellsBeforeBaseline, " of ", f.cellCount, "\n");
  text += core::concat(
      "tracker: killed every ", f.trackerEvery, " frames and started again ", f.trackerDownFrames,
      " frames later: ", f.trackerKills, " kills, ", f.trackerStarts,
      " starts; a valid gaze came back after ", f.restartsWithGazeBack, " of ", f.trackerStarts - 1,
      " restarts; the device reconnected ", f.deviceReconnects, " times and delivered ",
      f.deviceSamples, " samples; gaze valid in ", f.framesWithGaze, " of ", f.frames, " frames\n");
  text += row("", core::concat("frame ", f.baseline.frame), core::concat("frame ", f.end.frame),
              "change");
  const std::int64_t growth =
      static_cast<std::int64_t>(f.end.rssBytes) - static_cast<std::int64_t>(f.baseline.rssBytes);
  text += row("resident memory", megabytes(f.baseline.rssBytes), megabytes(f.end.rssBytes),
              signedMegabytes(growth));
  for (const CountedKind& kind : kKinds) {
    const std::int64_t before = f.baseline.live.*kind.count;
    const std::int64_t after = f.end.live.*kind.count;
    text +=
        row(std::string("live GL ") + kind.name + (kind.judged ? "" : " *"), std::to_string(before),
            std::to_string(after), core::concat(after - before >= 0 ? "+" : "", after - before));
  }
  text += core::concat("  (limits: resident memory +", megabytes(kSoakRssGrowthLimitBytes),
                       ", each count +0; * reported, not judged)\n");
  text += core::concat("highest resident memory at a cycle's end after frame ", f.baseline.frame,
                       ": ", megabytes(f.highestRssAfterBaseline.rssBytes), " (frame ",
                       f.highestRssAfterBaseline.frame, ")\n");
  char wall[96];
  std::snprintf(wall, sizeof wall, "wall time: %.0f s (%.1f ms a frame; not judged)\n", f.wallSec,
                f.frames > 0 ? 1000.0 * f.wallSec / f.frames : 0.0);
  text += wall;
  text += verdict.pass ? "result: PASS\n" : "result: FAIL\n";
  for (const std::string& failure : verdict.failures) text += "  " + failure + "\n";
  return text;
}

}  // namespace fovea::game
