#pragma once
// Entity: a generational handle. The index names a slot in the World; the
// generation counts how often that slot was reused, so a handle kept after its
// entity was destroyed no longer matches and is detected as stale.
#include <cstdint>
#include <functional>
#include <limits>

namespace fovea::ecs {

struct Entity {
  static constexpr std::uint32_t nullIndex = std::numeric_limits<std::uint32_t>::max();

  std::uint32_t index = nullIndex;
  std::uint32_t generation = 0;

  bool isNull() const { return index == nullIndex; }
  friend bool operator==(const Entity&, const Entity&) = default;
};

inline constexpr Entity nullEntity{};

}  // namespace fovea::ecs

template <>
struct std::hash<fovea::ecs::Entity> {
  std::size_t operator()(const fovea::ecs::Entity& e) const noexcept {
    return std::hash<std::uint64_t>{}((std::uint64_t{e.generation} << 32) | e.index);
  }
};
