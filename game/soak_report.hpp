#pragma once
// The soak run's figures, its verdict and its report (game/soak_run.hpp).
// Pass: resident memory grows by at most kSoakRssGrowthLimitBytes from the
// baseline checkpoint to the end, and the live GL textures, buffers,
// framebuffers and programs (gpu/live_objects.hpp) are the same at both;
// samplers and vertex arrays are reported beside them, and so is how often
// the gaze came back after a restart (that depends on real time: a loaded
// machine may render few frames before the next kill). Counted, never
// timed: the wall time is printed and judged by nothing.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/gpu/live_objects.hpp"

namespace fovea::game {

inline constexpr std::uint64_t kSoakRssGrowthLimitBytes = 2'000'000;  // 2 MB

// What is measured after a frame (a cycle's end, soak_schedule.hpp).
struct SoakCheckpoint {
  int frame = 0;  // frames rendered so far
  std::uint64_t rssBytes = 0;
  gpu::LiveGlObjects live;
};

struct SoakFigures {
  std::string setup;  // one line: scene, size, paths, display, gaze device
  int frames = 0;
  int cellsBeforeBaseline = 0;  // distinct AO cells rendered before the baseline
  int cellCount = 0;            // of the node's
  SoakCheckpoint baseline;
  SoakCheckpoint end;
  SoakCheckpoint highestRssAfterBaseline;  // the highest of the checkpoints after the baseline
  // The tracker.
  int trackerEvery = 0;
  int trackerDownFrames = 0;
  int trackerKills = 0;
  int trackerStarts = 0;
  int restartsWithGazeBack = 0;  // restarts after which a valid gaze arrived before the next kill
  std::uint64_t deviceReconnects = 0;
  std::uint64_t deviceSamples = 0;
  int framesWithGaze = 0;
  double wallSec = 0.0;  // not judged
};

struct SoakVerdict {
  bool pass = true;
  std::vector<std::string> failures;  // each names the figure, both values and the limit
};

SoakVerdict judgeSoak(const SoakFigures& figures);
// The whole report, ending in "result: PASS" or "result: FAIL" and the failures.
std::string describeSoak(const SoakFigures& figures, const SoakVerdict& verdict);

}  // namespace fovea::game
