#pragma once
// fovea-walk --soak: a long headless run that proves nothing leaks. It
// renders --frames frames (default 10,000 at 160 × 90) through the game's
// frame path (FrameRenderer, one executor, one AO history, as the window),
// cycling through every AO cell and camera path (game/soak_schedule.hpp),
// with the gaze from `fovea fake-tracker` on loopback, a real process that
// it kills every --tracker-every frames and starts again some frames later
// (game/tracker_process.hpp). After each 250-frame cycle it measures the
// resident memory and the live GL objects; the report (game/soak_report.hpp)
// compares the cycle end at --soak-baseline with the last. The report is
// printed and written whole to --out/soak.txt; a FAIL is an error (exit 1).
// docs/game.md, "The soak run".
#include "engine/core/result.hpp"
#include "game/walk_options.hpp"

namespace fovea::game {

core::Result<void> runSoak(const WalkOptions& options);

}  // namespace fovea::game
