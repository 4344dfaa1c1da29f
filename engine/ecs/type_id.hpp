#pragma once
// A small dense integer per C++ type, so that component sets and resources can
// live in plain vectors indexed by type instead of hash maps keyed by typeid.
#include <atomic>
#include <cstdint>
#include <type_traits>

namespace fovea::ecs {

using TypeId = std::uint32_t;

namespace detail {
inline TypeId nextTypeId() {
  static std::atomic<TypeId> counter{0};
  return counter.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace detail

// The same type gives the same id for the life of the process.
template <class T>
TypeId typeIdOf() {
  static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "use the plain component type");
  static const TypeId id = detail::nextTypeId();
  return id;
}

}  // namespace fovea::ecs
