#include "engine/anim/speed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::anim {

double SpeedProfile::distanceAt(double x) const {
  if (!std::isfinite(x)) return 0.0;
  x = std::clamp(x, 0.0, 1.0);
  const double r = std::clamp(rampFraction, 0.0, 0.5);
  const double cruise = 1.0 / (1.0 - r);  // the trapezoid's area is 1
  if (r <= 0.0) return x;
  if (x < r) return 0.5 * cruise * x * x / r;
  if (x > 1.0 - r) {
    const double left = 1.0 - x;
    return 1.0 - 0.5 * cruise * left * left / r;
  }
  return cruise * (0.5 * r + (x - r));
}

double SpeedProfile::speedAt(double x) const {
  if (!std::isfinite(x)) return 0.0;
  x = std::clamp(x, 0.0, 1.0);
  const double r = std::clamp(rampFraction, 0.0, 0.5);
  const double cruise = 1.0 / (1.0 - r);
  if (r <= 0.0) return 1.0;
  if (x < r) return cruise * x / r;
  if (x > 1.0 - r) return cruise * (1.0 - x) / r;
  return cruise;
}

}  // namespace fovea::anim
