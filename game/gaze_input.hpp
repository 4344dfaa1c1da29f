#pragma once
// The gaze for each frame: a device opened from its string (--gaze) behind a
// gaze::GazeTracker, whose FoveaGaze the renderer reads as it is. Shared by
// the window (mouse, trackers) and the headless tour (synthetic, trace).
#include <memory>
#include <string>

#include "engine/core/result.hpp"
#include "engine/gaze/device_spec.hpp"
#include "engine/gaze/gaze_tracker.hpp"

namespace fovea::game {

class GazeInput {
 public:
  static core::Result<GazeInput> open(const std::string& deviceText,
                                      const foveation::DisplayGeometry& display, gaze::Clock clock,
                                      gaze::CursorPositionCallback cursor = {});
  // Drains the device at `nowSec`: the frame's gaze for the renderer.
  const foveation::FoveaGaze& update(double nowSec) { return tracker_->update(nowSec); }
  const foveation::FoveaGaze& foveaGaze() const { return tracker_->foveaGaze(); }
  const gaze::Gaze& gaze() const { return tracker_->gaze(); }
  std::string describe() const { return tracker_->device().describe(); }
  // The device's counts (samples, reconnects, connected), for the soak's report.
  gaze::GazeDeviceStats deviceStats() const { return tracker_->device().stats(); }

 private:
  explicit GazeInput(std::unique_ptr<gaze::GazeTracker> tracker) : tracker_(std::move(tracker)) {}
  std::unique_ptr<gaze::GazeTracker> tracker_;
};

}  // namespace fovea::game
