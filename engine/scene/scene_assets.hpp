#pragma once
// The meshes, materials and textures that entities refer to by handle.
// Append-only, so handles stay valid for the life of the scene.
#include <atomic>
#include <cassert>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/scene/material.hpp"
#include "engine/scene/mesh_data.hpp"
#include "engine/scene/scene_handles.hpp"
#include "engine/scene/texture_data.hpp"

namespace fovea::scene {

// A number of its own for each SceneAssets made (copies share it: same
// handles, same data), so GPU caches keyed by handle know whose handles they hold.
inline std::uint64_t nextSceneAssetsId() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

struct SceneAssets {
  std::uint64_t id = nextSceneAssetsId();
  std::vector<MeshData> meshes;
  std::vector<Material> materials;
  std::vector<TextureData> textures;

  MeshHandle add(MeshData mesh) {
    meshes.push_back(std::move(mesh));
    return {static_cast<std::uint32_t>(meshes.size() - 1)};
  }
  MaterialHandle add(Material material) {
    materials.push_back(std::move(material));
    return {static_cast<std::uint32_t>(materials.size() - 1)};
  }
  TextureHandle add(TextureData texture) {
    textures.push_back(std::move(texture));
    return {static_cast<std::uint32_t>(textures.size() - 1)};
  }

  const MeshData& mesh(MeshHandle h) const {
    assert(h.index < meshes.size());
    return meshes[h.index];
  }
  const Material& material(MaterialHandle h) const {
    assert(h.index < materials.size());
    return materials[h.index];
  }
  const TextureData& texture(TextureHandle h) const {
    assert(h.index < textures.size());
    return textures[h.index];
  }
};

}  // namespace fovea::scene
