#pragma once
// One sparse set per component type: `sparse_[entity.index]` gives the
// position in the packed arrays `dense_` (entities) and `data_` (components),
// so that iterating a component type walks contiguous memory and lookup is
// two array reads. Removal swaps the last element into the hole.
#include <cassert>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "engine/ecs/entity.hpp"

namespace fovea::ecs {

// The part of a set that does not depend on the component type; the World
// uses it to remove a destroyed entity from every set.
class SparseSetBase {
 public:
  static constexpr std::uint32_t absent = std::numeric_limits<std::uint32_t>::max();

  virtual ~SparseSetBase() = default;

  // Sets only ever hold live entities (destroy removes from all), so the
  // index alone decides membership.
  bool contains(Entity e) const { return e.index < sparse_.size() && sparse_[e.index] != absent; }
  std::size_t size() const { return dense_.size(); }
  const std::vector<Entity>& entities() const { return dense_; }
  // Position of `e` in the packed arrays; only valid when contains(e).
  std::uint32_t positionOf(Entity e) const { return sparse_[e.index]; }
  // Position of `e`, or `absent`: membership test and lookup in one read.
  std::uint32_t find(Entity e) const {
    return e.index < sparse_.size() ? sparse_[e.index] : absent;
  }

  virtual void remove(Entity e) = 0;

  // Raw sparse array for views, which read it in their inner loop.
  const std::uint32_t* sparseData() const { return sparse_.data(); }
  std::size_t sparseSize() const { return sparse_.size(); }

 protected:
  // Appends `e` to the dense array; returns its position.
  std::uint32_t insertEntity(Entity e) {
    if (e.index >= sparse_.size()) sparse_.resize(std::size_t{e.index} + 1, absent);
    const auto position = static_cast<std::uint32_t>(dense_.size());
    sparse_[e.index] = position;
    dense_.push_back(e);
    return position;
  }
  // Moves the last entity into the hole at `position` and drops the last slot.
  void eraseEntityAt(std::uint32_t position) {
    const Entity removed = dense_[position];
    const Entity last = dense_.back();
    dense_[position] = last;
    sparse_[last.index] = position;
    sparse_[removed.index] = absent;
    dense_.pop_back();
  }

 private:
  std::vector<std::uint32_t> sparse_;
  std::vector<Entity> dense_;
};

template <class T>
class ComponentSet final : public SparseSetBase {
 public:
  template <class... Args>
  T& emplace(Entity e, Args&&... args) {
    assert(!contains(e) && "entity already has this component");
    insertEntity(e);
    if constexpr (std::is_aggregate_v<T>) {
      return data_.emplace_back(T{std::forward<Args>(args)...});
    } else {
      return data_.emplace_back(std::forward<Args>(args)...);
    }
  }

  void remove(Entity e) override {
    if (!contains(e)) return;
    const std::uint32_t position = positionOf(e);
    if (position + 1 != data_.size()) data_[position] = std::move(data_.back());
    data_.pop_back();
    eraseEntityAt(position);
  }

  T& get(Entity e) {
    assert(contains(e));
    return data_[positionOf(e)];
  }
  const T& get(Entity e) const {
    assert(contains(e));
    return data_[positionOf(e)];
  }
  T* tryGet(Entity e) { return contains(e) ? &data_[positionOf(e)] : nullptr; }

  // Packed component at a dense position; views use it for the set they walk.
  T& atPosition(std::uint32_t position) { return data_[position]; }
  T* data() { return data_.data(); }

 private:
  std::vector<T> data_;
};

}  // namespace fovea::ecs
