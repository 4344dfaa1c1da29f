#include "engine/gaze/gaze_filter.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::gaze {
namespace {

constexpr double kMaxAbsPx = 1e7;

bool usablePosition(glm::dvec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::abs(p.x) <= kMaxAbsPx &&
         std::abs(p.y) <= kMaxAbsPx;
}

}  // namespace

GazeFilter::GazeFilter(const foveation::DisplayGeometry& display, GazeFilterSettings settings)
    : display_(display),
      settings_(settings),
      ivt_(display, settings.ivt),
      oneEuro_(settings.oneEuroSettings),
      degreesPerPixel_(display.degreesPerPixelX(display.centrePx())) {
  gaze_.positionPx = display_.centrePx();
}

void GazeFilter::enterState(GazeState state) {
  if (state == gaze_.state) return;
  if (state == GazeState::fixation) ++counters_.fixations;
  if (state == GazeState::saccade) ++counters_.saccades;
  if (state == GazeState::lost) ++counters_.losses;
  gaze_.state = state;
}

const Gaze& GazeFilter::loseGaze(double frameTimeSec) {
  gaze_.valid = false;
  gaze_.velocityDegPerSec = 0.0;
  enterState(GazeState::lost);
  sampleState_ = GazeState::lost;
  ivt_.reset();
  oneEuro_.reset();
  gaze_.ageSec = lastValidTimeSec_ ? std::max(0.0, frameTimeSec - *lastValidTimeSec_) : 0.0;
  return gaze_;
}

Gaze GazeFilter::update(std::span<const GazeSample> samples, double frameTimeSec) {
  // Pool of the newest run of samples in one state.
  glm::dvec2 poolSum{0.0, 0.0};
  int poolCount = 0;
  double newestValidSec = 0.0;
  double newestVelocity = gaze_.velocityDegPerSec;
  bool anyValid = false;
  bool stateChanged = false;  // within this frame's samples
  for (const GazeSample& sample : samples) {
    ++counters_.samples;
    if (!std::isfinite(sample.timeSec) || (lastTimeSec_ && sample.timeSec < *lastTimeSec_)) {
      ++counters_.rejectedSamples;
      continue;
    }
    lastTimeSec_ = sample.timeSec;
    if (!sample.valid || !usablePosition(sample.positionPx)) {
      ++counters_.invalidSamples;
      continue;
    }
    const auto label = ivt_.classify(sample.timeSec, sample.positionPx);
    const GazeState state = label.saccade ? GazeState::saccade : GazeState::fixation;
    if (state != sampleState_ && settings_.poolSinceStateChange) {
      poolSum = {0.0, 0.0};
      poolCount = 0;
    }
    if (state != sampleState_) {
      enterState(state);
      stateChanged = true;
    }
    sampleState_ = state;
    poolSum += sample.positionPx;
    ++poolCount;
    newestValidSec = sample.timeSec;
    newestVelocity = label.velocityDegPerSec;
    anyValid = true;
  }
  if (!std::isfinite(frameTimeSec)) frameTimeSec = anyValid ? newestValidSec : 0.0;

  if (anyValid) {
    glm::dvec2 position = poolSum / double(poolCount);
    if (settings_.oneEuro) {
      // Filter in degrees so the settings are screen-independent. A new
      // fixation starts the filter afresh at its own position, so the filter
      // smooths the jitter within fixations and never drags a landing saccade.
      const glm::dvec2 degrees = position * degreesPerPixel_;
      if (sampleState_ == GazeState::saccade || stateChanged)
        oneEuro_.resetTo(degrees, newestValidSec);
      else
        position = oneEuro_.filter(degrees, newestValidSec) / degreesPerPixel_;
    }
    gaze_.positionPx = position;
    gaze_.valid = true;
    gaze_.velocityDegPerSec = newestVelocity;
    lastValidTimeSec_ = newestValidSec;
  } else if (lastValidTimeSec_ && frameTimeSec - *lastValidTimeSec_ <= settings_.holdInvalidSec &&
             !(lastTimeSec_ && frameTimeSec - *lastTimeSec_ > settings_.maxSilenceSec)) {
    // Hold the last position through a blink; state and valid stay as they were.
  } else {
    loseGaze(frameTimeSec);
  }
  gaze_.ageSec = lastValidTimeSec_ ? std::max(0.0, frameTimeSec - *lastValidTimeSec_) : 0.0;
  return gaze_;
}

}  // namespace fovea::gaze
