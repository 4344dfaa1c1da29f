#include "engine/gaze/gaze_system.hpp"

namespace fovea::gaze {

void addGazeSystem(ecs::World& world, std::shared_ptr<GazeTracker> tracker, Clock clock) {
  world.setResource(tracker->gaze());
  world.setResource(tracker->foveaGaze());
  world.addSystem(ecs::Phase::gaze, "gaze filter",
                  [tracker = std::move(tracker), clock = std::move(clock)](ecs::World& w, double) {
                    w.resource<foveation::FoveaGaze>() = tracker->update(clock());
                    w.resource<Gaze>() = tracker->gaze();
                  });
}

}  // namespace fovea::gaze
