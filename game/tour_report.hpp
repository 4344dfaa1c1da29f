#pragma once
// The headless tour's record: one row per rendered frame and AO mode (the
// tour renders each path frame with full and with gaze-dependent AO,
// alternating which goes first, so both see the same views and the same
// machine state), the CSV, and the summary with the ratios gaze / full.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/timer.hpp"
#include "engine/passes/gd_ssao.hpp"

namespace fovea::game {

struct TourRow {
  int frame = 0;
  double timeSec = 0.0;
  passes::AoMode mode = passes::AoMode::full;
  glm::dvec2 gazePx{0.0};
  bool gazeValid = false;
  double meanSamples = 0.0;
  std::optional<gpu::FrameTimings> timings;  // none when the GPU had not finished it
};

// The AO pass's time: the pass named "ssao" (GD-SSAO and full SSAO alike).
std::optional<double> aoPassMs(const gpu::FrameTimings& timings);

// frame,time_s,mode,gaze_x,gaze_y,gaze_valid,mean_samples,ao_ms,frame_ms,passes
// (passes: name=ms;name=ms...; timing columns empty where a frame was not timed).
std::string tourCsv(const std::vector<TourRow>& rows);

// Path frames before this one (frame 0, where the shaders compile on first
// use) are left out of the summary's medians.
inline constexpr int kTourWarmupFrames = 1;

struct TourSummary {
  int timedPairs = 0;                             // frames with both modes timed
  int firstTimedFrame = -1, lastTimedFrame = -1;  // path frames (frames.csv's column)
  double aoMsFull = 0.0, aoMsGaze = 0.0;          // medians
  double frameMsFull = 0.0, frameMsGaze = 0.0;    // medians
  double meanSamplesGaze = 0.0, samplesFull = 0.0;
  std::string timingMode;
  double aoRatio() const { return aoMsFull > 0.0 ? aoMsGaze / aoMsFull : 0.0; }
  double frameRatio() const { return frameMsFull > 0.0 ? frameMsGaze / frameMsFull : 0.0; }
};

// Medians over the frames after the warm-up where both modes have times, so
// the ratios compare like with like.
TourSummary summariseTour(const std::vector<TourRow>& rows);
std::string describeSummary(const TourSummary& summary, const std::string& header);

}  // namespace fovea::game
