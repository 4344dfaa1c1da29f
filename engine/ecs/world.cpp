#include "engine/ecs/world.hpp"

namespace fovea::ecs {

Entity World::create() {
  std::uint32_t index;
  if (!freeSlots_.empty()) {
    index = freeSlots_.back();
    freeSlots_.pop_back();
  } else {
    index = static_cast<std::uint32_t>(generations_.size());
    assert(index != Entity::nullIndex && "out of entity slots");
    generations_.push_back(0);
    slotAlive_.push_back(false);
  }
  slotAlive_[index] = true;
  ++aliveCount_;
  return Entity{index, generations_[index]};
}

bool World::alive(Entity e) const {
  return e.index < generations_.size() && slotAlive_[e.index] &&
         generations_[e.index] == e.generation;
}

void World::destroy(Entity e) {
  if (!alive(e)) return;
  if (changes_.iterating()) {
    changes_.defer([this, e] { destroyNow(e); });
    return;
  }
  destroyNow(e);
}

void World::destroyNow(Entity e) {
  // Destroyed twice in one loop: the second deferred change finds it gone.
  if (!alive(e)) return;
  for (auto& set : sets_) {
    if (set != nullptr) set->remove(e);
  }
  slotAlive_[e.index] = false;
  // Bumping the generation is what makes every copy of `e` stale.
  ++generations_[e.index];
  freeSlots_.push_back(e.index);
  --aliveCount_;
}

}  // namespace fovea::ecs
