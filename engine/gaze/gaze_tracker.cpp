#include "engine/gaze/gaze_tracker.hpp"

#include <algorithm>
#include <cassert>

#include "engine/core/clock.hpp"

namespace fovea::gaze {

GazeTracker::GazeTracker(std::unique_ptr<GazeDevice> device,
                         const foveation::DisplayGeometry& display, GazeFilterSettings settings,
                         FoveaWideningSettings widening)
    : device_(std::move(device)),
      filter_(display, settings),
      widening_(widening),
      centrePx_(display.centrePx()) {
  assert(device_);
  foveaGaze_.positionPx = centrePx_;
}

const foveation::FoveaGaze& GazeTracker::update(double frameTimeSec) {
  samples_.clear();
  const core::Stopwatch poll;
  device_->poll(samples_);
  longestPollMs_ = std::max(longestPollMs_, poll.elapsedMs());
  Gaze gaze = filter_.update(samples_, frameTimeSec);
  // A device that lost its tracker (connection closed or given up on) will
  // send nothing to hold a blink for: the gaze is lost this frame.
  if (!device_->stats().connected) gaze = filter_.loseGaze(frameTimeSec);
  // The filter reports (0, 0) until its first valid sample: rest at the centre until then.
  const bool seen = gaze.valid || gaze.positionPx != glm::dvec2(0.0);
  foveaGaze_ = {.positionPx = seen ? gaze.positionPx : centrePx_,
                .valid = gaze.valid,
                .adjustment = widening_.update(gaze, frameTimeSec)};
  return foveaGaze_;
}

GazeTrackerStats GazeTracker::stats() const {
  return {device_->stats(), filter_.counters(), samples_.size(), longestPollMs_};
}

}  // namespace fovea::gaze
