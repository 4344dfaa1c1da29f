#pragma once
// fovea-walk --headless --still --flicker: the flicker a viewer would see
// from gaze jitter and saccades (issue 13, item 5; the paper's Sect. 3.3).
// The camera and the scene hold still (tour_stage.hpp) while the synthetic
// gaze (or a trace) moves through the game's GazeTracker, filter and fovea
// widening. Each frame is rendered with full-32 and GD-SSAO at s = 1, 1.5
// and 2, each variant on its own executor; the displayed frames are read
// back and, per variant and frame t ≥ 1, the JND map of frame t against
// frame t − 1 from frame t's gaze (flicker_meter.hpp) goes into
// flicker.csv, and the run's figures into flicker.txt (flicker_report.hpp).
//
// Full-32 does not depend on the gaze, so on a still camera its frames must
// be identical and its flicker exactly 0: the run checks that and fails
// (after writing both files, to look at) if not.
#include "engine/core/result.hpp"
#include "game/walk_options.hpp"

namespace fovea::game {

core::Result<void> runFlickerTour(const WalkOptions& options);

}  // namespace fovea::game
