#pragma once
// Ease in and out for a path travelled at constant speed: the speed ramps up
// linearly for `rampFraction` of the duration, cruises, then ramps down
// (a trapezoid). Acceleration is bounded and the cruise is exactly constant,
// which is what the walkthrough's camera paths want (smoothstep would never
// cruise). rampFraction 0 is constant speed throughout.
namespace fovea::anim {

struct SpeedProfile {
  double rampFraction = 0.15;  // of the duration, for each of the two ramps; in [0, 0.5]

  // Fraction of the distance covered after the fraction x of the time, both in [0, 1].
  double distanceAt(double x) const;
  // d distanceAt / dx: the cruise speed is 1 / (1 − rampFraction).
  double speedAt(double x) const;
};

}  // namespace fovea::anim
