// Structural changes inside a view loop take effect when the loop ends.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <vector>

#include "engine/ecs/world.hpp"

namespace fovea::ecs {
namespace {

struct Counter {
  int value;
};
struct Marked {
  int by;
};

TEST(DeferredChanges, DestroyInsideLoopVisitsEveryEntityOnceAndAppliesAfter) {
  World world;
  std::vector<Entity> entities;
  for (int i = 0; i < 10; ++i) {
    entities.push_back(world.create());
    world.emplace<Counter>(entities.back(), i);
  }
  int visits = 0;
  world.view<Counter>().each([&](Entity e, Counter& c) {
    ++visits;
    if (c.value % 2 == 0) world.destroy(e);
    // Still alive until the loop ends.
    EXPECT_TRUE(world.alive(e));
  });
  EXPECT_EQ(visits, 10);
  EXPECT_EQ(world.aliveCount(), 5u);
  EXPECT_EQ(world.count<Counter>(), 5u);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(world.alive(entities[i]), i % 2 == 1) << i;
}

TEST(DeferredChanges, EntitiesCreatedInsideLoopAreNotVisitedByThatLoop) {
  World world;
  for (int i = 0; i < 3; ++i) world.emplace<Counter>(world.create(), i);
  int visits = 0;
  std::vector<Entity> created;
  world.view<Counter>().each([&](Counter& c) {
    ++visits;
    const Entity e = world.create();
    created.push_back(e);
    Counter& pending = world.emplace<Counter>(e, 0);
    pending.value = 100 + c.value;  // the pending component can be filled in
    EXPECT_FALSE(world.has<Counter>(e));
  });
  EXPECT_EQ(visits, 3);
  EXPECT_EQ(world.count<Counter>(), 6u);
  ASSERT_EQ(created.size(), 3u);
  EXPECT_EQ(world.get<Counter>(created[0]).value + world.get<Counter>(created[1]).value +
                world.get<Counter>(created[2]).value,
            100 + 101 + 102);
}

TEST(DeferredChanges, RemoveInsideLoopIsAppliedAfter) {
  World world;
  for (int i = 0; i < 4; ++i) {
    const Entity e = world.create();
    world.emplace<Counter>(e, i);
    world.emplace<Marked>(e, i);
  }
  int visits = 0;
  world.view<Counter, Marked>().each([&](Entity e, Counter&, Marked&) {
    ++visits;
    world.remove<Marked>(e);
    EXPECT_TRUE(world.has<Marked>(e));
  });
  EXPECT_EQ(visits, 4);
  EXPECT_EQ(world.count<Marked>(), 0u);
  EXPECT_EQ(world.count<Counter>(), 4u);
}

TEST(DeferredChanges, NestedLoopsApplyOnlyWhenTheOutermostEnds) {
  World world;
  for (int i = 0; i < 3; ++i) world.emplace<Counter>(world.create(), i);
  std::size_t pendingAfterInner = 0;
  bool first = true;
  world.view<Counter>().each([&](Entity outer, Counter&) {
    if (!first) return;
    first = false;
    world.view<Counter>().each([&](Entity inner, Counter&) {
      if (inner != outer) world.destroy(inner);
    });
    pendingAfterInner = world.pendingChangeCount();
  });
  EXPECT_EQ(pendingAfterInner, 2u);
  EXPECT_EQ(world.aliveCount(), 1u);
  EXPECT_FALSE(world.iterating());
}

TEST(DeferredChanges, EmplaceOnEntityDestroyedEarlierInTheSameLoopIsDropped) {
  World world;
  const Entity e = world.create();
  world.emplace<Counter>(e, 1);
  world.view<Counter>().each([&](Entity current, Counter&) {
    world.destroy(current);
    world.emplace<Marked>(current, 5);
  });
  EXPECT_FALSE(world.alive(e));
  EXPECT_EQ(world.count<Marked>(), 0u);
}

TEST(DeferredChanges, OutsideALoopChangesAreImmediate) {
  World world;
  const Entity e = world.create();
  world.emplace<Counter>(e, 3);
  EXPECT_TRUE(world.has<Counter>(e));
  world.destroy(e);
  EXPECT_FALSE(world.alive(e));
  EXPECT_EQ(world.pendingChangeCount(), 0u);
}

}  // namespace
}  // namespace fovea::ecs
