#include "engine/render/collect_lights.hpp"

#include <cmath>

#include "engine/ecs/world.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::render {

SceneLights collectSceneLights(ecs::World& world, const glm::mat4& view) {
  SceneLights lights;
  const glm::mat3 rotation(view);
  world.view<scene::Transform, scene::Light>().each([&](const scene::Transform& transform,
                                                        const scene::Light& light) {
    const glm::vec3 radiance = light.color * light.intensity;
    const glm::vec3 direction = glm::normalize(rotation * scene::lightDirection(transform.world));
    if (light.type == scene::LightType::directional) {
      lights.directional.push_back({direction, radiance});
      return;
    }
    PointLight point;
    point.positionView = glm::vec3(view * transform.world[3]);
    point.rangeM = light.rangeM;
    point.radiance = radiance;
    if (light.type == scene::LightType::spot) {
      point.spotDirectionView = direction;
      point.cosInner = std::cos(light.innerConeRad);
      point.cosOuter = std::cos(light.outerConeRad);
    }
    lights.points.push_back(point);
  });
  return lights;
}

}  // namespace fovea::render
