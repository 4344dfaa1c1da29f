#include "engine/gaze/gaze_sample.hpp"

#include "engine/core/clock.hpp"
#include "engine/gaze/gaze.hpp"

namespace fovea::gaze {

const char* gazeSourceName(GazeSource source) {
  switch (source) {
    case GazeSource::mouse: return "mouse";
    case GazeSource::trace: return "trace";
    case GazeSource::synthetic: return "synthetic";
    case GazeSource::opengaze: return "opengaze";
    case GazeSource::pupil: return "pupil";
  }
  return "?";
}

const char* gazeStateName(GazeState state) {
  switch (state) {
    case GazeState::fixation: return "fixation";
    case GazeState::saccade: return "saccade";
    case GazeState::lost: return "lost";
  }
  return "?";
}

Clock steadyClock() {
  return [] { return core::steadySeconds(); };
}

}  // namespace fovea::gaze
