#include "engine/gaze/one_euro_filter.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace fovea::gaze {
namespace {

double smoothingFactor(double cutoffHz, double dtSec) {
  const double tau = 1.0 / (2.0 * std::numbers::pi * cutoffHz);
  return 1.0 / (1.0 + tau / dtSec);
}

}  // namespace

void OneEuroFilter::resetTo(glm::dvec2 value, double timeSec) {
  initialised_ = true;
  value_ = value;
  derivative_ = {0.0, 0.0};
  lastTimeSec_ = timeSec;
}

glm::dvec2 OneEuroFilter::filter(glm::dvec2 value, double timeSec) {
  if (!initialised_) {
    resetTo(value, timeSec);
    return value_;
  }
  const double dt = timeSec - lastTimeSec_;
  if (!(dt > 0.0)) return value_;
  lastTimeSec_ = timeSec;
  const glm::dvec2 rawDerivative = (value - value_) / dt;
  derivative_ += smoothingFactor(settings_.derivativeCutoffHz, dt) * (rawDerivative - derivative_);
  const double cutoff = settings_.minCutoffHz + settings_.beta * glm::length(derivative_);
  value_ += smoothingFactor(cutoff, dt) * (value - value_);
  return value_;
}

}  // namespace fovea::gaze
