#pragma once
// view<A, B>().each(f): calls f for every entity that has all of A, B, ...
// It walks the smallest of the sets and looks the entity up in the others.
// f may take (Entity, A&, B&, ...) or (A&, B&, ...). Structural changes made
// inside f are deferred to the end of the loop (see DeferredChanges).
#include <array>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>

#include "engine/ecs/deferred_changes.hpp"
#include "engine/ecs/sparse_set.hpp"

namespace fovea::ecs {

template <class... Ts>
class View {
  static_assert(sizeof...(Ts) >= 1, "a view needs at least one component type");

 public:
  // A null set means no entity has that component yet: the view is empty.
  View(DeferredChanges& changes, ComponentSet<Ts>*... sets) : changes_(changes), sets_(sets...) {}

  template <class F>
  void each(F&& f) {
    const std::size_t driver = smallestSetIndex();
    if (driver == noSet) return;
    DeferredChanges::Scope scope(changes_);
    // Choose the loop instantiation in which the driving set is known at
    // compile time, so that the inner loop has no per-component branch on it.
    // (The fold's value only stops it early; the cast says so to clang's -Wunused-value.)
    [&]<std::size_t... Ds>(std::index_sequence<Ds...>) {
      static_cast<void>(((driver == Ds ? (loop<Ds>(f), true) : false) || ...));
    }
    (std::index_sequence_for<Ts...>{});
  }

  // Number of entities the loop would visit at most (the smallest set).
  std::size_t sizeHint() const {
    const std::size_t driver = smallestSetIndex();
    return driver == noSet ? 0 : allSets()[driver]->size();
  }

 private:
  static constexpr std::size_t noSet = sizeof...(Ts);

  std::array<const SparseSetBase*, sizeof...(Ts)> allSets() const {
    return {std::get<ComponentSet<Ts>*>(sets_)...};
  }

  // Index in Ts of the smallest set; noSet if some type has no set at all.
  std::size_t smallestSetIndex() const {
    const auto all = allSets();
    std::size_t smallest = noSet;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (all[k] == nullptr) return noSet;
      if (smallest == noSet || all[k]->size() < all[smallest]->size()) smallest = k;
    }
    return smallest;
  }

  // What the inner loop needs of one set, read once before the loop so that
  // the compiler need not reload it after every call of f.
  template <class T>
  struct Cursor {
    T* data;
    const std::uint32_t* sparse;
    std::size_t sparseSize;
  };

  template <std::size_t Driver, class F>
  void loop(F& f) {
    const SparseSetBase& driver = *std::get<Driver>(sets_);
    // Changes are deferred, so the driving set does not change during the loop.
    const Entity* entities = driver.entities().data();
    const std::size_t count = driver.size();
    const std::tuple<Cursor<Ts>...> cursors{
        Cursor<Ts>{std::get<ComponentSet<Ts>*>(sets_)->data(),
                   std::get<ComponentSet<Ts>*>(sets_)->sparseData(),
                   std::get<ComponentSet<Ts>*>(sets_)->sparseSize()}...};
    for (std::size_t i = 0; i < count; ++i) {
      const Entity e = entities[i];
      bool hasAll = true;
      const std::tuple<Ts*...> components =
          lookupAll<Driver>(cursors, e, i, hasAll, std::index_sequence_for<Ts...>{});
      if (hasAll) invoke(f, e, components);
    }
  }

  template <std::size_t Driver, std::size_t... Ks>
  static std::tuple<Ts*...> lookupAll(const std::tuple<Cursor<Ts>...>& cursors, Entity e,
                                      std::size_t i, bool& hasAll, std::index_sequence<Ks...>) {
    return {lookup<Ks == Driver>(std::get<Ks>(cursors), e, i, hasAll)...};
  }

  // The driving set is indexed by loop position; the others need one sparse
  // read, which also tells whether `e` has the component (else hasAll = false).
  template <bool IsDriver, class T>
  static T* lookup(const Cursor<T>& cursor, Entity e, std::size_t i, bool& hasAll) {
    if constexpr (IsDriver) {
      return cursor.data + i;
    } else {
      if (e.index >= cursor.sparseSize || cursor.sparse[e.index] == SparseSetBase::absent) {
        hasAll = false;
        return nullptr;
      }
      return cursor.data + cursor.sparse[e.index];
    }
  }

  template <class F>
  static void invoke(F& f, Entity e, const std::tuple<Ts*...>& components) {
    if constexpr (std::is_invocable_v<F&, Entity, Ts&...>) {
      std::apply([&](Ts*... c) { f(e, *c...); }, components);
    } else {
      static_assert(std::is_invocable_v<F&, Ts&...>, "each() takes f(Entity, Ts&...) or f(Ts&...)");
      std::apply([&](Ts*... c) { f(*c...); }, components);
    }
  }

  DeferredChanges& changes_;
  std::tuple<ComponentSet<Ts>*...> sets_;
};

}  // namespace fovea::ecs
