#pragma once
// Maps a tracker's own timestamps onto the steady clock. The offset is the
// smallest (arrival - tracker time) seen: the sample that travelled fastest
// bounds the latency, and the tracker's even sample spacing is kept instead
// of the network's jitter. A tracker clock that jumps (restart) resets it.
#include <algorithm>
#include <cmath>
#include <limits>

namespace fovea::gaze {

class TrackerClockMapping {
 public:
  double toSteady(double trackerSec, double arrivalSec) {
    const double offset = arrivalSec - trackerSec;
    if (!std::isfinite(trackerSec)) return arrivalSec;
    // Reset when the tracker clock went backwards or the estimate is off by more
    // than kResetSec (a tracker restarted or paused).
    if (!std::isfinite(offset_) || trackerSec < lastTrackerSec_ || offset - offset_ > kResetSec)
      offset_ = offset;
    offset_ = std::min(offset_, offset);
    lastTrackerSec_ = trackerSec;
    return trackerSec + offset_;
  }
  void reset() {
    offset_ = std::numeric_limits<double>::quiet_NaN();
    lastTrackerSec_ = -std::numeric_limits<double>::infinity();
  }

 private:
  static constexpr double kResetSec = 0.5;
  double offset_ = std::numeric_limits<double>::quiet_NaN();
  double lastTrackerSec_ = -std::numeric_limits<double>::infinity();
};

}  // namespace fovea::gaze
