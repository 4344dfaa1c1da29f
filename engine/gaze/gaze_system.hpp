#pragma once
// The thin ECS adapter: a gaze-phase system that updates a GazeTracker once
// a frame and stores its output as World resources: the renderer's
// foveation::FoveaGaze and the filter's Gaze behind it. The gaze logic
// itself knows nothing of the ECS.
#include <memory>

#include "engine/ecs/world.hpp"
#include "engine/gaze/gaze_tracker.hpp"

namespace fovea::gaze {

// `clock` gives the frame's steady time (virtual clocks in tests and the bench).
void addGazeSystem(ecs::World& world, std::shared_ptr<GazeTracker> tracker,
                   Clock clock = steadyClock());

}  // namespace fovea::gaze
