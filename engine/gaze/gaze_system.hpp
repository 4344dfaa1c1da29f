#pragma once
// The thin ECS adapter: a gaze-phase system that updates a GazeTracker once
// a frame and stores the result as World resources (`Gaze`, and the
// `FoveaAdjustment` the renderer applies to s). The gaze logic itself knows
// nothing of the ECS.
#include <memory>

#include "engine/ecs/world.hpp"
#include "engine/gaze/fovea_widening.hpp"
#include "engine/gaze/gaze_tracker.hpp"

namespace fovea::gaze {

// `clock` gives the frame's steady time (virtual clocks in tests and the bench).
void addGazeSystem(ecs::World& world, std::shared_ptr<GazeTracker> tracker,
                   FoveaWideningSettings widening = {}, Clock clock = steadyClock());

}  // namespace fovea::gaze
