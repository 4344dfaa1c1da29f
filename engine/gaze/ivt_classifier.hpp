#pragma once
// I-VT (velocity-threshold identification): a sample belongs to a saccade
// when the eye's angular velocity exceeds the threshold (default 30 deg/s).
// The velocity is measured over at least `velocityWindowSec` (against the
// newest earlier sample at least that old) so that a 1 kHz tracker's
// per-sample noise does not read as motion; angles come from the display
// geometry, so the threshold means the same on every screen.
#include <cstddef>
#include <deque>

#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/gaze_sample.hpp"

namespace fovea::gaze {

struct IvtSettings {
  double thresholdDegPerSec = 30.0;
  double velocityWindowSec = 0.004;  // one sample at 250 Hz, four at 1 kHz
  double maxGapSec = 0.1;            // a longer gap (blink, loss) restarts the estimate
};

class IvtClassifier {
 public:
  IvtClassifier(const foveation::DisplayGeometry& display, IvtSettings settings);
  struct Label {
    bool saccade = false;
    double velocityDegPerSec = 0.0;
  };
  // For valid samples with finite positions, in non-decreasing time order.
  // Samples with the same time as their reference (dt = 0) keep the
  // previous velocity instead of dividing by zero.
  Label classify(double timeSec, glm::dvec2 positionPx);
  void reset();
  const IvtSettings& settings() const { return settings_; }

 private:
  struct Point {
    double timeSec;
    glm::dvec2 positionPx;
  };
  foveation::DisplayGeometry display_;
  IvtSettings settings_;
  std::deque<Point> history_;
  double lastVelocity_ = 0.0;
};

}  // namespace fovea::gaze
