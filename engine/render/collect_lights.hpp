#pragma once
// The World's Light + Transform entities as the lighting pass's light list.
#include <glm/glm.hpp>

#include "engine/render/light_list.hpp"

namespace fovea::ecs {
class World;
}

namespace fovea::render {

// In view space: `view` is the camera's world-to-view matrix.
SceneLights collectSceneLights(ecs::World& world, const glm::mat4& view);

}  // namespace fovea::render
