#pragma once
// A synthetic observer for headless runs and tests: a seeded scan path of
// fixations and saccades whose ground truth is known, sampled like a tracker.
//
// - fixations last 200-400 ms (uniform), at points kept inside a margin;
// - saccades of 3-15 deg follow the main sequence: peak velocity
//   V = V0 (1 - exp(-A / C)), V0 = 600 deg/s, C = 12 deg, with a minimum-jerk
//   profile, whose peak velocity is 1.875 A / duration;
// - fixational jitter: Gaussian, 0.02 deg per sample (tremor plus tracker noise);
// - blinks: with a given probability a fixation contains one of 100-200 ms,
//   during which samples are invalid;
// - a constant calibration offset added to every reported position.
#include <cstdint>

#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/gaze_device.hpp"
#include "engine/gaze/seeded_random.hpp"

namespace fovea::gaze {

struct SyntheticObserverSettings {
  std::uint64_t seed = 1;
  double rateHz = 250.0;  // 30 .. 1000
  double fixationMinSec = 0.2;
  double fixationMaxSec = 0.4;
  double saccadeMinDeg = 3.0;
  double saccadeMaxDeg = 15.0;
  double mainSequenceV0DegPerSec = 600.0;
  double mainSequenceCDeg = 12.0;
  double jitterDeg = 0.02;
  double blinkProbability = 0.1;  // per fixation
  double blinkMinSec = 0.1;
  double blinkMaxSec = 0.2;
  glm::dvec2 calibrationOffsetPx{0.0, 0.0};
  double marginFraction = 0.1;  // fixation points stay this far inside the picture
};

enum class ObserverTruth { fixation, saccade, blink };

struct ObservedSample {
  GazeSample sample;    // what the tracker reports
  ObserverTruth truth;  // what the eye was doing
  glm::dvec2 truePx;    // where the eye really looked (no jitter, no offset)
};

class SyntheticObserver {
 public:
  SyntheticObserver(const foveation::DisplayGeometry& display, SyntheticObserverSettings settings,
                    double startSec = 0.0);
  double nextTimeSec() const;
  ObservedSample next();
  const SyntheticObserverSettings& settings() const { return settings_; }

 private:
  void planNextFixationAndSaccade();
  glm::dvec2 positionAt(double timeSec, ObserverTruth& truth) const;

  foveation::DisplayGeometry display_;
  SyntheticObserverSettings settings_;
  SeededRandom random_;
  double startSec_;
  std::uint64_t index_ = 0;
  // The current segment: a fixation at fixationPx from fixationStart, an
  // optional blink inside it, then a saccade to targetPx.
  glm::dvec2 fixationPx_{};
  glm::dvec2 targetPx_{};
  double fixationStartSec_ = 0.0;
  double saccadeStartSec_ = 0.0;
  double saccadeEndSec_ = 0.0;
  double blinkStartSec_ = 0.0;
  double blinkEndSec_ = 0.0;
};

// The observer as a device: each poll() hands out the samples whose time
// the clock has passed (at most 4096 per poll; older ones count as dropped).
class SyntheticGazeDevice final : public GazeDevice {
 public:
  SyntheticGazeDevice(const foveation::DisplayGeometry& display, SyntheticObserverSettings settings,
                      Clock clock = steadyClock());
  void poll(std::vector<GazeSample>& out) override;
  GazeDeviceStats stats() const override { return stats_; }
  std::string describe() const override;

 private:
  SyntheticObserver observer_;
  Clock clock_;
  GazeDeviceStats stats_;
};

}  // namespace fovea::gaze
