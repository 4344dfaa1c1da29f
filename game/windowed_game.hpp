#pragma once
// fovea-walk's window: walk the scene (or ride a camera path), light the
// candles by looking at them, switch AO modes and debug views. The keys are
// in docs/game.md and printed by H.
#include "engine/core/result.hpp"
#include "game/walk_options.hpp"

namespace fovea::game {

core::Result<void> runWindowedGame(const WalkOptions& options);

}  // namespace fovea::game
