#pragma once
// The 1-euro filter (Casiez, Roussel, Vogel, CHI 2012): a low-pass whose
// cut-off rises with speed, smoothing jitter at rest without lagging behind
// fast motion. Values here are in degrees of visual angle, so the settings
// do not depend on the screen.
#include <glm/vec2.hpp>

namespace fovea::gaze {

struct OneEuroSettings {
  double minCutoffHz = 1.0;  // smoothing at rest
  double beta = 0.05;        // cut-off increase per deg/s of speed
  double derivativeCutoffHz = 1.0;
};

class OneEuroFilter {
 public:
  explicit OneEuroFilter(OneEuroSettings settings = {}) : settings_(settings) {}
  // dt <= 0 (duplicate or backwards time) returns the previous output.
  glm::dvec2 filter(glm::dvec2 value, double timeSec);
  void reset() { initialised_ = false; }
  void resetTo(glm::dvec2 value, double timeSec);

 private:
  OneEuroSettings settings_;
  bool initialised_ = false;
  double lastTimeSec_ = 0.0;
  glm::dvec2 value_{};
  glm::dvec2 derivative_{};
};

}  // namespace fovea::gaze
