// The gaze-phase system puts the frame's FoveaGaze and Gaze into the World.
#include "engine/gaze/gaze_system.hpp"

#include <gtest/gtest.h>

#include "engine/gaze/synthetic_observer.hpp"
#include "engine/gaze/trace_device.hpp"

namespace fovea::gaze {
namespace {

TEST(GazeSystem, StoresTheFilteredGazeAsAResource) {
  const auto display = foveation::DisplayGeometry::paper();
  double now = 0.0;
  const auto clock = [&] { return now; };
  // A trace: fixation at (100, 200) for 0.5 s, then a lost tracker.
  GazeTrace trace{display, {}};
  for (int i = 0; i <= 125; ++i) trace.samples.push_back({i / 250.0, {100.0, 200.0}, true});
  auto tracker = std::make_shared<GazeTracker>(
      std::make_unique<TraceReplayDevice>(trace, "fixation", clock, 0.0), display);
  ecs::World world;
  addGazeSystem(world, tracker, clock);
  for (int frame = 1; frame <= 30; ++frame) {
    now = frame / 60.0;
    world.runSystems(1.0 / 60.0);
  }
  EXPECT_EQ(world.resource<Gaze>().positionPx, glm::dvec2(100.0, 200.0));
  EXPECT_EQ(world.resource<Gaze>().state, GazeState::fixation);
  const auto& fovea = world.resource<foveation::FoveaGaze>();
  EXPECT_EQ(fovea, (foveation::FoveaGaze{{100.0, 200.0}, true, 1.0, false, false}));
  for (int frame = 31; frame <= 120; ++frame) {  // 1.5 s without samples
    now = frame / 60.0;
    world.runSystems(1.0 / 60.0);
  }
  EXPECT_EQ(world.resource<Gaze>().state, GazeState::lost);
  EXPECT_FALSE(world.resource<Gaze>().valid);
  EXPECT_TRUE(world.resource<foveation::FoveaGaze>().fullQuality);
  EXPECT_FALSE(world.resource<foveation::FoveaGaze>().valid);
}

}  // namespace
}  // namespace fovea::gaze
