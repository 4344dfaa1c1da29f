#pragma once
// The filtered gaze of one frame: what the renderer reads.
#include <glm/vec2.hpp>

namespace fovea::gaze {

enum class GazeState { fixation, saccade, lost };
const char* gazeStateName(GazeState state);

struct Gaze {
  glm::dvec2 positionPx{};  // window pixels, top-left origin; held while briefly invalid
  bool valid = false;       // false once the hold time after the last valid sample ran out
  GazeState state = GazeState::lost;
  double velocityDegPerSec = 0.0;  // I-VT velocity of the newest valid sample
  double ageSec = 0.0;             // frame time minus the time of the newest valid sample
};

}  // namespace fovea::gaze
