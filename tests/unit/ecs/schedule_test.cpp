// Systems run phase by phase (input, gaze, simulation, animation, render),
// in the order they were added within a phase, whatever order phases were added in.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/ecs/world.hpp"

namespace fovea::ecs {
namespace {

using ::testing::ElementsAre;

TEST(Schedule, RunsByPhaseThenDeclaredOrder) {
  World world;
  std::vector<std::string> calls;
  auto record = [&calls](std::string name) {
    return [&calls, name](World&, double) { calls.push_back(name); };
  };
  world.addSystem(Phase::render, "draw", record("draw"));
  world.addSystem(Phase::simulation, "physics", record("physics"));
  world.addSystem(Phase::input, "keys", record("keys"));
  world.addSystem(Phase::animation, "camera path", record("camera path"));
  world.addSystem(Phase::gaze, "pool", record("pool"));
  world.addSystem(Phase::simulation, "player", record("player"));
  world.addSystem(Phase::input, "mouse", record("mouse"));

  world.runSystems(0.016);
  EXPECT_THAT(calls,
              ElementsAre("keys", "mouse", "pool", "physics", "player", "camera path", "draw"));
  EXPECT_THAT(world.schedule().orderedNames(),
              ElementsAre("input/keys", "input/mouse", "gaze/pool", "simulation/physics",
                          "simulation/player", "animation/camera path", "render/draw"));
}

TEST(Schedule, SystemsReceiveTheFrameTimeAndTheWorld) {
  World world;
  struct Elapsed {
    double sec;
  };
  world.setResource(Elapsed{0.0});
  world.addSystem(Phase::simulation, "clock",
                  [](World& w, double dt) { w.resource<Elapsed>().sec += dt; });
  world.runSystems(0.25);
  world.runSystems(0.5);
  EXPECT_DOUBLE_EQ(world.resource<Elapsed>().sec, 0.75);
}

TEST(Schedule, RunPhaseRunsOnlyThatPhase) {
  World world;
  int input = 0;
  int render = 0;
  world.addSystem(Phase::input, "i", [&](World&, double) { ++input; });
  world.addSystem(Phase::render, "r", [&](World&, double) { ++render; });
  world.runPhase(Phase::render, 0.0);
  EXPECT_EQ(input, 0);
  EXPECT_EQ(render, 1);
}

}  // namespace
}  // namespace fovea::ecs
