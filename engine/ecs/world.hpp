#pragma once
// World: entities, their components (one sparse set per type) and singleton
// resources (the active camera, settings). Not thread-safe; the gaze thread
// hands samples over through its own queue, which the frame drains.
//
// Inside a view loop, destroy/emplace/remove are deferred to the end of the
// outermost loop: the entity stays alive and components stay as they were
// until then; emplace returns a reference to the pending component, which is
// moved into the World when the loop ends. create() is immediate.
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "engine/ecs/deferred_changes.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/ecs/sparse_set.hpp"
#include "engine/ecs/type_id.hpp"
#include "engine/ecs/view.hpp"

namespace fovea::ecs {

class World {
 public:
  World() = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  Entity create();
  // A stale or null handle is ignored.
  void destroy(Entity e);
  bool alive(Entity e) const;
  std::size_t aliveCount() const { return aliveCount_; }

  template <class T, class... Args>
  T& emplace(Entity e, Args&&... args) {
    assert(alive(e) && "emplace on a dead entity");
    assert(!has<T>(e) && "entity already has this component");
    if (changes_.iterating()) {
      auto pending = std::make_shared<T>(makeComponent<T>(std::forward<Args>(args)...));
      changes_.defer([this, e, pending] {
        // Destroyed by an earlier deferred change: nothing to attach to.
        if (alive(e)) replaceOrEmplace<T>(e, std::move(*pending));
      });
      return *pending;
    }
    return setFor<T>().emplace(e, std::forward<Args>(args)...);
  }

  template <class T>
  void remove(Entity e) {
    if (!alive(e)) return;
    if (changes_.iterating()) {
      changes_.defer([this, e] { remove<T>(e); });
      return;
    }
    if (auto* set = existingSet<T>()) set->remove(e);
  }

  template <class T>
  bool has(Entity e) const {
    const auto* set = existingSet<T>();
    return alive(e) && set != nullptr && set->contains(e);
  }
  // The component must exist (programming error otherwise); see tryGet.
  template <class T>
  T& get(Entity e) {
    assert(has<T>(e));
    return existingSet<T>()->get(e);
  }
  template <class T>
  const T& get(Entity e) const {
    assert(has<T>(e));
    return existingSet<T>()->get(e);
  }
  template <class T>
  T* tryGet(Entity e) {
    auto* set = existingSet<T>();
    return alive(e) && set != nullptr ? set->tryGet(e) : nullptr;
  }
  template <class T>
  const T* tryGet(Entity e) const {
    return const_cast<World*>(this)->tryGet<T>(e);
  }
  template <class T>
  std::size_t count() const {
    const auto* set = existingSet<T>();
    return set == nullptr ? 0 : set->size();
  }

  template <class... Ts>
  View<Ts...> view() {
    return View<Ts...>(changes_, existingSet<Ts>()...);
  }

  // Singleton resources, one per type.
  template <class T>
  T& setResource(T value) {
    const TypeId id = typeIdOf<T>();
    if (id >= resources_.size()) resources_.resize(std::size_t{id} + 1);
    auto holder = std::make_unique<ResourceHolder<T>>(std::move(value));
    T& stored = holder->value;
    resources_[id] = std::move(holder);
    return stored;
  }
  // The resource must have been set (programming error otherwise); see tryResource.
  template <class T>
  T& resource() {
    T* found = tryResource<T>();
    assert(found != nullptr && "resource was never set");
    return *found;
  }
  template <class T>
  T* tryResource() {
    const TypeId id = typeIdOf<T>();
    if (id >= resources_.size() || resources_[id] == nullptr) return nullptr;
    return &static_cast<ResourceHolder<T>*>(resources_[id].get())->value;
  }
  template <class T>
  bool hasResource() {
    return tryResource<T>() != nullptr;
  }
  template <class T>
  void eraseResource() {
    const TypeId id = typeIdOf<T>();
    if (id < resources_.size()) resources_[id].reset();
  }

  // True while a view loop runs (structural changes are being deferred).
  bool iterating() const { return changes_.iterating(); }
  std::size_t pendingChangeCount() const { return changes_.pendingCount(); }

 private:
  struct ResourceBase {
    virtual ~ResourceBase() = default;
  };
  template <class T>
  struct ResourceHolder final : ResourceBase {
    explicit ResourceHolder(T v) : value(std::move(v)) {}
    T value;
  };

  template <class T, class... Args>
  static T makeComponent(Args&&... args) {
    if constexpr (std::is_aggregate_v<T>) {
      return T{std::forward<Args>(args)...};
    } else {
      return T(std::forward<Args>(args)...);
    }
  }

  template <class T>
  void replaceOrEmplace(Entity e, T&& value) {
    ComponentSet<T>& set = setFor<T>();
    if (set.contains(e)) {
      set.get(e) = std::move(value);
    } else {
      set.emplace(e, std::move(value));
    }
  }

  template <class T>
  ComponentSet<T>* existingSet() const {
    const TypeId id = typeIdOf<T>();
    return id < sets_.size() ? static_cast<ComponentSet<T>*>(sets_[id].get()) : nullptr;
  }
  template <class T>
  ComponentSet<T>& setFor() {
    const TypeId id = typeIdOf<T>();
    if (id >= sets_.size()) sets_.resize(std::size_t{id} + 1);
    if (sets_[id] == nullptr) sets_[id] = std::make_unique<ComponentSet<T>>();
    return *static_cast<ComponentSet<T>*>(sets_[id].get());
  }

  void destroyNow(Entity e);

  // Per slot: current generation and whether an entity lives there.
  std::vector<std::uint32_t> generations_;
  std::vector<bool> slotAlive_;
  std::vector<std::uint32_t> freeSlots_;
  std::size_t aliveCount_ = 0;

  std::vector<std::unique_ptr<SparseSetBase>> sets_;
  std::vector<std::unique_ptr<ResourceBase>> resources_;
  DeferredChanges changes_;
};

}  // namespace fovea::ecs
