#pragma once
// The gaze for each frame: a device from its string, a GazeTracker and the
// FoveaWidening policy, turned into the renderer's FrameGaze. Shared by the
// window (mouse, trackers) and the headless tour (synthetic, trace).
#include <memory>
#include <string>

#include "engine/core/result.hpp"
#include "engine/gaze/device_spec.hpp"
#include "engine/gaze/fovea_widening.hpp"
#include "engine/gaze/gaze_tracker.hpp"
#include "engine/passes/composite_frame.hpp"

namespace fovea::game {

class GazeInput {
 public:
  static core::Result<GazeInput> open(const std::string& deviceText,
                                      const foveation::DisplayGeometry& display, gaze::Clock clock,
                                      gaze::CursorPositionCallback cursor = {});
  // Drains the device at `nowSec` and returns what the renderer needs.
  passes::FrameGaze update(double nowSec, const foveation::DisplayGeometry& display);
  const gaze::Gaze& gaze() const { return tracker_->gaze(); }
  const gaze::FoveaAdjustment& adjustment() const { return adjustment_; }
  std::string describe() const { return tracker_->device().describe(); }

 private:
  GazeInput(std::unique_ptr<gaze::GazeTracker> tracker) : tracker_(std::move(tracker)) {}
  std::unique_ptr<gaze::GazeTracker> tracker_;
  gaze::FoveaWidening widening_;
  gaze::FoveaAdjustment adjustment_;
};

}  // namespace fovea::game
