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
    if (current_.fullQuality && spell < settings_.returnAfterSec) return current_;
    current_ = {};
    return current_;
  }
  if (spell >= settings_.fullQualityAfterSec) {
    current_ = {1.0, true};
    return current_;
  }
  current_ = {
      gaze.state == GazeState::lost || !gaze.valid ? settings_.lostScale : settings_.saccadeScale,
      current_.fullQuality};
  return current_;
}

}  // namespace fovea::gaze
