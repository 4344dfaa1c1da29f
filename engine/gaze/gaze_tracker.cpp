#include "engine/gaze/gaze_tracker.hpp"

#include <algorithm>
#include <cassert>

#include "engine/core/clock.hpp"

namespace fovea::gaze {

GazeTracker::GazeTracker(std::unique_ptr<GazeDevice> device,
                         const foveation::DisplayGeometry& display, GazeFilterSettings settings)
    : device_(std::move(device)), filter_(display, settings) {
  assert(device_);
}

Gaze GazeTracker::update(double frameTimeSec) {
  samples_.clear();
  const core::Stopwatch poll;
  device_->poll(samples_);
  longestPollMs_ = std::max(longestPollMs_, poll.elapsedMs());
  return filter_.update(samples_, frameTimeSec);
}

GazeTrackerStats GazeTracker::stats() const {
  return {device_->stats(), filter_.counters(), samples_.size(), longestPollMs_};
}

}  // namespace fovea::gaze
