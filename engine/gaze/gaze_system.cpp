#include "engine/gaze/gaze_system.hpp"

namespace fovea::gaze {

void addGazeSystem(ecs::World& world, std::shared_ptr<GazeTracker> tracker,
                   FoveaWideningSettings widening, Clock clock) {
  world.setResource(tracker->gaze());
  world.setResource(FoveaAdjustment{});
  auto policy = std::make_shared<FoveaWidening>(widening);
  world.addSystem(
      ecs::Phase::gaze, "gaze filter",
      [tracker = std::move(tracker), policy, clock = std::move(clock)](ecs::World& w, double) {
        const double now = clock();
        const Gaze gaze = tracker->update(now);
        w.resource<Gaze>() = gaze;
        w.resource<FoveaAdjustment>() = policy->update(gaze, now);
      });
}

}  // namespace fovea::gaze
