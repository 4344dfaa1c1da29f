#include "engine/render/collect_draws.hpp"

#include <algorithm>

#include "engine/ecs/world.hpp"
#include "engine/render/frustum.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::render {

GBufferDrawList collectGBufferDraws(ecs::World& world, const scene::SceneAssets& assets,
                                    const glm::mat4& viewProjection, bool useTextures) {
  const Frustum frustum = frustumFromViewProjection(viewProjection);
  GBufferDrawList list;
  world.view<scene::Transform, scene::MeshRenderer>().each(
      [&](const scene::Transform& transform, const scene::MeshRenderer& renderer) {
        if (!intersects(frustum, renderer.worldBounds)) {
          ++list.culled;
          return;
        }
        const scene::Material& material = assets.material(renderer.material);
        const bool textured =
            useTextures && material.diffuseTexture.has_value() && assets.mesh(renderer.mesh).hasUvs;
        list.draws.push_back({renderer.mesh, renderer.material, transform.world, textured});
      });
  // One program switch at most, and material state grouped.
  std::stable_sort(list.draws.begin(), list.draws.end(),
                   [](const GBufferDraw& a, const GBufferDraw& b) {
                     if (a.textured != b.textured) return !a.textured;
                     return a.material.index < b.material.index;
                   });
  return list;
}

core::Result<DrawList> uploadDraws(const GBufferDrawList& list, const scene::SceneAssets& assets,
                                   GpuSceneCache& cache) {
  DrawList out;
  out.culled = list.culled;
  out.draws.reserve(list.draws.size());
  for (const GBufferDraw& draw : list.draws) {
    const scene::Material& material = assets.material(draw.material);
    GpuDraw gpu;
    gpu.mesh = &cache.meshes.get(draw.mesh, assets);
    gpu.world = draw.world;
    gpu.diffuse = material.diffuseColor;
    gpu.specular = material.specularColor;
    gpu.shininess = material.shininess;
    if (draw.textured) {
      auto texture = cache.textures.get(*material.diffuseTexture, assets);
      if (!texture)
        return core::prefixed(texture.error(), "g-buffer: material '" + material.name + "': ");
      gpu.baseColor = *texture;
      out.baseColorSampler = &cache.textures.sampler();
    }
    out.draws.push_back(gpu);
  }
  return out;
}

}  // namespace fovea::render
