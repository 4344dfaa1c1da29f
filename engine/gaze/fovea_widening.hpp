#pragma once
// How the renderer should react to the gaze's state: in a saccade or while
// the tracker is lost, widen the fovea (multiply the calibration scale s);
// when that lasts longer than fullQualityAfterSec, fall back to full quality.
// A fixation must last returnAfterSec before the narrow fovea returns, so a
// flaky tracker does not make the picture flip back and forth.
#include "engine/gaze/gaze.hpp"

namespace fovea::gaze {

struct FoveaWideningSettings {
  double saccadeScale = 2.0;         // multiplies s during a saccade
  double lostScale = 3.0;            // multiplies s while lost (before the fallback)
  double fullQualityAfterSec = 0.5;  // not fixating for this long: full quality
  double returnAfterSec = 0.1;       // fixating again for this long: back to foveation
};

struct FoveaAdjustment {
  double scaleMultiplier = 1.0;
  bool fullQuality = false;
  bool operator==(const FoveaAdjustment&) const = default;
};

class FoveaWidening {
 public:
  explicit FoveaWidening(FoveaWideningSettings settings = {}) : settings_(settings) {}
  FoveaAdjustment update(const Gaze& gaze, double frameTimeSec);

 private:
  FoveaWideningSettings settings_;
  bool fixating_ = false;
  bool started_ = false;
  double since_ = 0.0;  // when the current fixating / not-fixating spell began
  FoveaAdjustment current_;
};

}  // namespace fovea::gaze
