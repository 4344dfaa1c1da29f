#pragma once
// One call for what a frame of the deferred pipeline needs from the World:
// the G-buffer's draw list (culled, uploaded) and the lights in view space.
#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "engine/render/light_list.hpp"

namespace fovea::ecs {
class World;
}
namespace fovea::scene {
struct SceneAssets;
}

namespace fovea::render {

struct FrameLists {
  DrawList draws;
  SceneLights lights;
};

// `useTextures` false draws every material untextured (scene feature "textured" off).
core::Result<FrameLists> collectFrameLists(ecs::World& world, const scene::SceneAssets& assets,
                                           GpuSceneCache& cache, const glm::mat4& view,
                                           const glm::mat4& projection, bool useTextures = true);

}  // namespace fovea::render
