// Singleton resources: one per type, replaced by setResource.
#include <gtest/gtest.h>

#include <string>

#include "engine/ecs/world.hpp"

namespace fovea::ecs {
namespace {

struct Settings {
  int samples;
};
struct ActiveCameraName {
  std::string name;
};

TEST(Resource, AbsentUntilSet) {
  World world;
  EXPECT_FALSE(world.hasResource<Settings>());
  EXPECT_EQ(world.tryResource<Settings>(), nullptr);
}

TEST(Resource, SetThenReadAndModify) {
  World world;
  world.setResource(Settings{32});
  world.setResource(ActiveCameraName{"nave"});
  world.resource<Settings>().samples = 16;
  EXPECT_EQ(world.resource<Settings>().samples, 16);
  EXPECT_EQ(world.resource<ActiveCameraName>().name, "nave");
}

TEST(Resource, SetAgainReplaces) {
  World world;
  world.setResource(Settings{2});
  world.setResource(Settings{8});
  EXPECT_EQ(world.resource<Settings>().samples, 8);
  world.eraseResource<Settings>();
  EXPECT_FALSE(world.hasResource<Settings>());
}

TEST(Resource, EachWorldHasItsOwn) {
  World a;
  World b;
  a.setResource(Settings{1});
  EXPECT_FALSE(b.hasResource<Settings>());
}

}  // namespace
}  // namespace fovea::ecs
