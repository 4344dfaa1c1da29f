#pragma once
// fovea-walk --headless: plays a camera path frame by frame through EGL and
// renders every frame twice, with full and with gaze-dependent AO (the order
// alternates per frame, each mode on its own executor so the timer rings
// never mix), writes every k-th frame as PNG, a per-frame CSV and a summary
// with the AO-pass and frame-time ratios gaze / full. With --still the camera
// and the scene hold still while the gaze moves (tour_stage.hpp); with
// --flicker the run measures flicker instead (flicker_tour.hpp).
#include "engine/core/result.hpp"
#include "game/walk_options.hpp"

namespace fovea::game {

core::Result<void> runHeadlessTour(const WalkOptions& options);

}  // namespace fovea::game
