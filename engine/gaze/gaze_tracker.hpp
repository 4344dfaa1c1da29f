#pragma once
// A device, a filter and the fovea-widening policy together: once per frame,
// update() drains the device (never blocks), filters the samples into the
// frame's Gaze and turns it into the foveation::FoveaGaze the renderer reads.
// This is the one place a tracker's output becomes the renderer's gaze.
#include <memory>
#include <vector>

#include "engine/foveation/fovea_gaze.hpp"
#include "engine/gaze/fovea_widening.hpp"
#include "engine/gaze/gaze_device.hpp"
#include "engine/gaze/gaze_filter.hpp"

namespace fovea::gaze {

struct GazeTrackerStats {
  GazeDeviceStats device;
  GazeFilterCounters filter;
  std::size_t samplesLastFrame = 0;
  double longestPollMs = 0.0;  // the longest device poll() so far
};

class GazeTracker {
 public:
  GazeTracker(std::unique_ptr<GazeDevice> device, const foveation::DisplayGeometry& display,
              GazeFilterSettings settings = {}, FoveaWideningSettings widening = {});
  // The frame's gaze for the renderer, from the samples that arrived since
  // the last call; `frameTimeSec` on the device's clock.
  const foveation::FoveaGaze& update(double frameTimeSec);
  const foveation::FoveaGaze& foveaGaze() const { return foveaGaze_; }
  // The filter's state behind it (fixation / saccade / lost, velocity, age).
  const Gaze& gaze() const { return filter_.gaze(); }
  GazeTrackerStats stats() const;
  GazeDevice& device() { return *device_; }
  // The samples of the last update, e.g. for recording or a debug overlay.
  const std::vector<GazeSample>& lastSamples() const { return samples_; }

 private:
  std::unique_ptr<GazeDevice> device_;
  GazeFilter filter_;
  FoveaWidening widening_;
  glm::dvec2 centrePx_;
  foveation::FoveaGaze foveaGaze_;
  std::vector<GazeSample> samples_;
  double longestPollMs_ = 0.0;
};

}  // namespace fovea::gaze
