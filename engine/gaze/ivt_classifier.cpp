#include "engine/gaze/ivt_classifier.hpp"

#include <cmath>

namespace fovea::gaze {

IvtClassifier::IvtClassifier(const foveation::DisplayGeometry& display, IvtSettings settings)
    : display_(display), settings_(settings) {}

void IvtClassifier::reset() {
  history_.clear();
  lastVelocity_ = 0.0;
}

IvtClassifier::Label IvtClassifier::classify(double timeSec, glm::dvec2 positionPx) {
  if (!history_.empty() && timeSec - history_.back().timeSec > settings_.maxGapSec) reset();
  // Reference: the newest sample at least one window older; else the oldest kept.
  const double cutoff = timeSec - settings_.velocityWindowSec;
  while (history_.size() >= 2 && history_[1].timeSec <= cutoff) history_.pop_front();
  constexpr std::size_t kMaxHistory = 4096;  // bounds memory on a burst of equal timestamps
  if (history_.size() > kMaxHistory) history_.pop_front();
  if (!history_.empty()) {
    const Point& reference = history_.front();
    const double dt = timeSec - reference.timeSec;
    if (dt > 1e-9) {
      const double velocity = display_.eccentricityDeg(reference.positionPx, positionPx) / dt;
      if (std::isfinite(velocity)) lastVelocity_ = velocity;
    }
  }
  history_.push_back({timeSec, positionPx});
  return {lastVelocity_ > settings_.thresholdDegPerSec, lastVelocity_};
}

}  // namespace fovea::gaze
