#pragma once
// GPU copies of the scene's base-colour textures (SRGB8_ALPHA8, mipmapped),
// uploaded once per TextureHandle on first use and kept apart per
// SceneAssets (by its id), like GpuMeshRegistry does for meshes.
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/sampler.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/scene/scene_handles.hpp"

namespace fovea::scene {
struct SceneAssets;
}

namespace fovea::render {

class GpuTextureRegistry {
 public:
  // Fails when the TextureData is malformed (size or byte count), naming the texture.
  core::Result<const gpu::Texture2D*> get(scene::TextureHandle handle,
                                          const scene::SceneAssets& assets);
  std::size_t uploadCount() const { return uploads_; }
  // The one sampler base-colour textures are drawn with (trilinear, repeat),
  // made on first use.
  const gpu::Sampler& sampler();

 private:
  std::unique_ptr<gpu::Sampler> sampler_;
  std::map<std::uint64_t, std::vector<std::unique_ptr<gpu::Texture2D>>>
      textures_;  // by SceneAssets::id
  std::size_t uploads_ = 0;
};

}  // namespace fovea::render
