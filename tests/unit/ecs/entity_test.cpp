// Entity lifetime: generations make old handles stale, slots are reused,
// destroy removes every component.
#include <gtest/gtest.h>

#include "engine/ecs/world.hpp"

namespace fovea::ecs {
namespace {

struct Health {
  int points;
};
struct Tag {};

TEST(Entity, NewEntityIsAliveAndNullIsNot) {
  World world;
  const Entity e = world.create();
  EXPECT_TRUE(world.alive(e));
  EXPECT_FALSE(world.alive(nullEntity));
  EXPECT_EQ(world.aliveCount(), 1u);
}

TEST(Entity, DestroyedHandleIsStaleEvenAfterSlotReuse) {
  World world;
  const Entity first = world.create();
  world.destroy(first);
  EXPECT_FALSE(world.alive(first));
  const Entity second = world.create();
  // The slot is reused with the next generation, so the old handle must not match.
  EXPECT_EQ(second.index, first.index);
  EXPECT_EQ(second.generation, first.generation + 1);
  EXPECT_TRUE(world.alive(second));
  EXPECT_FALSE(world.alive(first));
  EXPECT_EQ(world.tryGet<Health>(first), nullptr);
}

TEST(Entity, StaleHandleDoesNotReachTheNewEntitysComponents) {
  World world;
  const Entity first = world.create();
  world.destroy(first);
  const Entity second = world.create();
  world.emplace<Health>(second, 7);
  EXPECT_FALSE(world.has<Health>(first));
  EXPECT_EQ(world.tryGet<Health>(first), nullptr);
  world.destroy(first);  // stale: ignored
  EXPECT_TRUE(world.alive(second));
  EXPECT_EQ(world.get<Health>(second).points, 7);
}

TEST(Entity, DestroyRemovesAllComponents) {
  World world;
  const Entity a = world.create();
  const Entity b = world.create();
  world.emplace<Health>(a, 1);
  world.emplace<Tag>(a);
  world.emplace<Health>(b, 2);
  world.destroy(a);
  EXPECT_EQ(world.count<Health>(), 1u);
  EXPECT_EQ(world.count<Tag>(), 0u);
  EXPECT_EQ(world.get<Health>(b).points, 2);
}

TEST(Entity, RemoveKeepsOtherEntitiesComponentsIntact) {
  World world;
  std::vector<Entity> entities;
  for (int i = 0; i < 5; ++i) {
    entities.push_back(world.create());
    world.emplace<Health>(entities.back(), i * 10);
  }
  // Removing from the middle swaps the last element into the hole.
  world.remove<Health>(entities[1]);
  EXPECT_FALSE(world.has<Health>(entities[1]));
  EXPECT_TRUE(world.alive(entities[1]));
  EXPECT_EQ(world.get<Health>(entities[0]).points, 0);
  EXPECT_EQ(world.get<Health>(entities[2]).points, 20);
  EXPECT_EQ(world.get<Health>(entities[3]).points, 30);
  EXPECT_EQ(world.get<Health>(entities[4]).points, 40);
}

}  // namespace
}  // namespace fovea::ecs
