#include "engine/gaze/fovea_widening.hpp"

namespace fovea::gaze {

FoveaAdjustment FoveaWidening::update(const Gaze& gaze, double frameTimeSec) {
  const bool fixating = gaze.valid && gaze.state == GazeState::fixation;
  if (!started_ || fixating != fixating_) {
    started_ = true;
    fixating_ = fixating;
    since_ = frameTimeSec;
  }
  const double spell = frameTimeSec - since_;
  if (fixating) {
    if (current_.inFallback() && spell < settings_.returnAfterSec) return current_;
    current_ = {};
    return current_;
  }
  // A lost gaze (the blink hold ran out, or the device lost its tracker) is
  // stale: the eye may have moved anywhere since, so a fovea widened around
  // it would still be wrong where the viewer looks. Fall back at once.
  if (!gaze.valid || spell >= settings_.fullQualityAfterSec) {
    current_ =
        settings_.fallback == GazeFallback::fullQuality
            ? FoveaAdjustment{.scaleMultiplier = 1.0, .fullQuality = true}
            : FoveaAdjustment{.scaleMultiplier = settings_.centreScale, .atScreenCentre = true};
    return current_;
  }
  // A saccade: widen; a fallback already in force stays until a fixation has lasted.
  if (current_.inFallback()) return current_;
  current_ = {.scaleMultiplier = settings_.saccadeScale};
  return current_;
}

}  // namespace fovea::gaze
