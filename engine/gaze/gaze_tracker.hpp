#pragma once
// A device and a filter together: once per frame, update() drains the
// device (never blocks) and filters the samples into the frame's Gaze.
// This is what the ECS gaze phase (or any other frame loop) calls.
#include <memory>
#include <vector>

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
              GazeFilterSettings settings = {});
  Gaze update(double frameTimeSec);
  const Gaze& gaze() const { return filter_.gaze(); }
  GazeTrackerStats stats() const;
  GazeDevice& device() { return *device_; }
  // The samples of the last update, e.g. for recording or a debug overlay.
  const std::vector<GazeSample>& lastSamples() const { return samples_; }

 private:
  std::unique_ptr<GazeDevice> device_;
  GazeFilter filter_;
  std::vector<GazeSample> samples_;
  double longestPollMs_ = 0.0;
};

}  // namespace fovea::gaze
