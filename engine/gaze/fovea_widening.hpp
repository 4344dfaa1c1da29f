#pragma once
// How the renderer should react to the gaze's state: in a saccade, widen the
// fovea (multiply the calibration scale s); when the gaze is lost, or not
// fixating lasts longer than fullQualityAfterSec, fall back: to full quality
// (default), or to fixed foveation at the screen centre with a wider fovea.
// A fixation must last returnAfterSec before the narrow fovea returns, so a
// flaky tracker does not make the picture flip back and forth.
#include "engine/foveation/fovea_gaze.hpp"
#include "engine/gaze/gaze.hpp"

namespace fovea::gaze {

enum class GazeFallback { fullQuality, centreFoveation };

struct FoveaWideningSettings {
  double saccadeScale = 2.0;         // multiplies s during a saccade
  double fullQualityAfterSec = 0.5;  // in saccades for this long: full quality
  double returnAfterSec = 0.1;       // fixating again for this long: back to foveation
  GazeFallback fallback = GazeFallback::fullQuality;
  double centreScale = 3.0;  // multiplies s in the centre-foveation fallback
};

using foveation::FoveaAdjustment;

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
