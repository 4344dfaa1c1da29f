#include "engine/render/frame_lists.hpp"

#include "engine/render/collect_draws.hpp"
#include "engine/render/collect_lights.hpp"

namespace fovea::render {

core::Result<FrameLists> collectFrameLists(ecs::World& world, const scene::SceneAssets& assets,
                                           GpuSceneCache& cache, const glm::mat4& view,
                                           const glm::mat4& projection, bool useTextures) {
  auto draws = uploadDraws(collectGBufferDraws(world, assets, projection * view, useTextures),
                           assets, cache);
  if (!draws) return std::unexpected(draws.error());
  return FrameLists{std::move(*draws), collectSceneLights(world, view)};
}

}  // namespace fovea::render
