#include "engine/reference/contrast_sensitivity.hpp"

#include <cmath>

namespace fovea::reference {

BartenCsf::BartenCsf(double adaptingCdM2, double fieldDeg)
    : a0_(540.0 * std::pow(1.0 + 0.7 / adaptingCdM2, -0.2)),
      b_(0.3 * std::pow(1.0 + 100.0 / adaptingCdM2, 0.15)),
      fieldDeg_(fieldDeg) {}

double BartenCsf::operator()(double u) const {
  constexpr double c = 0.06;
  const double a = a0_ / (1.0 + 12.0 / (fieldDeg_ * (1.0 + u / 3.0) * (1.0 + u / 3.0)));
  // exp(−b·u)·√(1 + c·exp(b·u)) = √(exp(−2bu) + c·exp(−bu)): no overflow at
  // high u, where exp(b·u) alone would reach infinity.
  const double e = std::exp(-b_ * u);
  return a * u * std::sqrt(e * e + c * e);
}

double bartenSensitivity(double cyclesPerDegree, double adaptingCdM2, double fieldDeg) {
  return BartenCsf(adaptingCdM2, fieldDeg)(cyclesPerDegree);
}

double contrastThreshold(double eccentricityDeg, double cyclesPerDegree, double k,
                         double adaptingCdM2, double fieldDeg) {
  return std::exp(k * cyclesPerDegree * eccentricityDeg) /
         bartenSensitivity(cyclesPerDegree, adaptingCdM2, fieldDeg);
}

}  // namespace fovea::reference
