#pragma once
// Handles into SceneAssets. Plain indices, typed so that a mesh handle cannot
// be passed where a material is expected; engine/gpu keeps its GPU copies in
// vectors with the same indices.
#include <cstdint>

namespace fovea::scene {

struct MeshHandle {
  std::uint32_t index = 0;
  friend bool operator==(const MeshHandle&, const MeshHandle&) = default;
};
struct MaterialHandle {
  std::uint32_t index = 0;
  friend bool operator==(const MaterialHandle&, const MaterialHandle&) = default;
};
struct TextureHandle {
  std::uint32_t index = 0;
  friend bool operator==(const TextureHandle&, const TextureHandle&) = default;
};

}  // namespace fovea::scene
