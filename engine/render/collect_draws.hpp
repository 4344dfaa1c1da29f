#pragma once
// From the World to the G-buffer pass's draw list, in two steps:
//
//   collectGBufferDraws   CPU only: frustum culling, variant choice, sort
//   uploadDraws           GPU: meshes and textures through the GpuSceneCache
//
// The first is unit-tested without GL; the second is what addGBufferPass reads.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "engine/scene/scene_handles.hpp"

namespace fovea::ecs {
class World;
}
namespace fovea::scene {
struct SceneAssets;
}

namespace fovea::render {

struct GBufferDraw {
  scene::MeshHandle mesh;
  scene::MaterialHandle material;
  glm::mat4 world{1.0f};
  bool textured = false;  // the material has a base-colour texture and the mesh has UVs
};

struct GBufferDrawList {
  std::vector<GBufferDraw> draws;  // visible, untextured first, then by material
  std::size_t culled = 0;          // MeshRenderers outside the frustum
};

// The visible draws of `world` (entities with Transform + MeshRenderer;
// worldBounds as updateWorldBounds left them). `useTextures` false draws
// every material untextured.
GBufferDrawList collectGBufferDraws(ecs::World& world, const scene::SceneAssets& assets,
                                    const glm::mat4& viewProjection, bool useTextures = true);

// Uploads what the draws use (once per scene) and resolves their materials.
// Fails when a texture is malformed, naming the material and the texture.
core::Result<DrawList> uploadDraws(const GBufferDrawList& list, const scene::SceneAssets& assets,
                                   GpuSceneCache& cache);

}  // namespace fovea::render
