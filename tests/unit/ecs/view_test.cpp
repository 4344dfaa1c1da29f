// Views visit exactly the entities that have every listed component.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "engine/ecs/world.hpp"

namespace fovea::ecs {
namespace {

using ::testing::UnorderedElementsAre;

struct Position {
  float x;
};
struct Velocity {
  float dx;
};
struct Frozen {};

TEST(View, VisitsOnlyEntitiesWithAllComponents) {
  World world;
  const Entity both1 = world.create();
  const Entity onlyPosition = world.create();
  const Entity both2 = world.create();
  const Entity onlyVelocity = world.create();
  world.emplace<Position>(both1, 1.0f);
  world.emplace<Velocity>(both1, 10.0f);
  world.emplace<Position>(onlyPosition, 2.0f);
  world.emplace<Position>(both2, 3.0f);
  world.emplace<Velocity>(both2, 30.0f);
  world.emplace<Velocity>(onlyVelocity, 40.0f);

  std::vector<Entity> visited;
  world.view<Position, Velocity>().each([&](Entity e, Position& p, Velocity& v) {
    visited.push_back(e);
    p.x += v.dx;
  });
  EXPECT_THAT(visited, UnorderedElementsAre(both1, both2));
  EXPECT_FLOAT_EQ(world.get<Position>(both1).x, 11.0f);
  EXPECT_FLOAT_EQ(world.get<Position>(both2).x, 33.0f);
  EXPECT_FLOAT_EQ(world.get<Position>(onlyPosition).x, 2.0f);
}

TEST(View, ComponentOrderInTheViewDoesNotMatter) {
  World world;
  const Entity e = world.create();
  world.emplace<Position>(e, 1.0f);
  world.emplace<Velocity>(e, 2.0f);
  int calls = 0;
  world.view<Velocity, Position>().each([&](Velocity& v, Position& p) {
    ++calls;
    EXPECT_FLOAT_EQ(v.dx, 2.0f);
    EXPECT_FLOAT_EQ(p.x, 1.0f);
  });
  EXPECT_EQ(calls, 1);
}

TEST(View, WalksTheSmallestSet) {
  World world;
  for (int i = 0; i < 100; ++i) world.emplace<Position>(world.create(), float(i));
  const Entity frozen = world.create();
  world.emplace<Position>(frozen, -1.0f);
  world.emplace<Frozen>(frozen);
  // Frozen has one element, so the view needs at most one visit.
  EXPECT_EQ((world.view<Position, Frozen>().sizeHint()), 1u);
  std::vector<Entity> visited;
  world.view<Position, Frozen>().each([&](Entity e, Position&, Frozen&) { visited.push_back(e); });
  EXPECT_THAT(visited, UnorderedElementsAre(frozen));
}

TEST(View, TypeNobodyHasGivesAnEmptyView) {
  World world;
  world.emplace<Position>(world.create(), 1.0f);
  int calls = 0;
  world.view<Position, Frozen>().each([&](Position&, Frozen&) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(View, LookupInTheOtherSetSurvivesRemovalsThatReorderIt) {
  World world;
  std::vector<Entity> entities;
  for (int i = 0; i < 6; ++i) {
    entities.push_back(world.create());
    world.emplace<Position>(entities.back(), float(i));
    world.emplace<Velocity>(entities.back(), float(100 * i));
  }
  // Reorders Velocity's packed array relative to Position's.
  world.remove<Velocity>(entities[0]);
  world.remove<Velocity>(entities[2]);
  float sum = 0;
  world.view<Position, Velocity>().each([&](Position& p, Velocity& v) {
    EXPECT_FLOAT_EQ(v.dx, 100.0f * p.x);
    sum += p.x;
  });
  EXPECT_FLOAT_EQ(sum, 1 + 3 + 4 + 5);
}

}  // namespace
}  // namespace fovea::ecs
