#pragma once
// A 9-point validation of the current gaze device (no UI here: the game
// draws the target that targetAt() names). Each target is shown for
// settleSec + collectSec; the samples of the collect part are averaged and
// the angle between that mean and the target is the target's error.
//
// Suggested calibration scale s: the GD-CSF cut-off fc(E) = E1 E2 / (E2 + E)
// meets the display limit f_d at the white-spot radius
// E_w(s) = E2 (s E1 / f_d - 1). s is chosen so that E_w grows by the mean
// error, i.e. the fovea still covers where the eye really looks:
//   s = max(1, f_d / E1 (1 + (max(E_w(1), 0) + error) / E2)).
#include <array>
#include <span>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/gd_csf.hpp"
#include "engine/gaze/gaze_sample.hpp"

namespace fovea::gaze {

struct CalibrationCheckSettings {
  double settleSec = 0.6;       // the eye finds the target; ignored
  double collectSec = 0.8;      // samples averaged
  double marginFraction = 0.1;  // targets at 10 %, 50 %, 90 % of width and height
  // GD-CSF constants (paper Sect. 3.1)
  double e1Cpd = foveation::kFovealCutoffCpd;
  double e2Deg = foveation::kHalfCutoffEccentricityDeg;
};

struct CalibrationResult {
  std::array<glm::dvec2, 9> targetsPx{};
  std::array<glm::dvec2, 9> meanGazePx{};
  std::array<double, 9> errorDeg{};
  double meanErrorDeg = 0.0;
  double maxErrorDeg = 0.0;
  double displayLimitCpd = 0.0;  // f_d: half the render pixels per degree at the centre
  double suggestedScale = 1.0;
};

double suggestedCalibrationScale(double meanErrorDeg, double displayLimitCpd, double e1Cpd,
                                 double e2Deg);

class CalibrationCheck {
 public:
  CalibrationCheck(const foveation::DisplayGeometry& display, double startSec,
                   CalibrationCheckSettings settings = {});
  static std::array<glm::dvec2, 9> targets(const foveation::DisplayGeometry& display,
                                           double marginFraction);
  // Index of the target to show at this time, or -1 once the check is over.
  int targetIndexAt(double timeSec) const;
  bool finished(double timeSec) const { return targetIndexAt(timeSec) < 0; }
  double endSec() const;
  // Assigns each valid sample to the target shown at its time.
  void addSamples(std::span<const GazeSample> samples);
  // An error naming the targets that got no valid sample.
  core::Result<CalibrationResult> result() const;

 private:
  foveation::DisplayGeometry display_;
  CalibrationCheckSettings settings_;
  double startSec_;
  std::array<glm::dvec2, 9> targets_;
  std::array<glm::dvec2, 9> sums_{};
  std::array<int, 9> counts_{};
};

}  // namespace fovea::gaze
