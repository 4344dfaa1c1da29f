#include "tools/bench/camera_choice.hpp"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/aabb.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"
#include "tools/option_text.hpp"

namespace fovea::tools {
namespace {

scene::Aabb sceneBounds(ecs::World& world) {
  scene::Aabb bounds;
  world.view<scene::MeshRenderer>().each(
      [&](const scene::MeshRenderer& renderer) { bounds.extend(renderer.worldBounds); });
  return bounds;
}

}  // namespace

core::Result<ChosenCamera> chooseCamera(const CameraChoice& choice, LoadedScene& loaded) {
  ChosenCamera camera;
  if (choice.fovDeg)
    camera.verticalFovRad = static_cast<float>(*choice.fovDeg * std::numbers::pi / 180.0);
  const auto& eye = choice.eye;
  const auto& lookAt = choice.lookAt;
  const auto& index = choice.index;
  if (eye.has_value() != lookAt.has_value())
    return core::fail("--eye and --look-at go together; give both or neither");
  if (eye) {
    if (index) return core::fail("--camera and --eye/--look-at exclude each other");
    auto from = cli::parseVec3(*eye);
    if (!from) return core::prefixed(from.error(), "--eye: ");
    auto to = cli::parseVec3(*lookAt);
    if (!to) return core::prefixed(to.error(), "--look-at: ");
    if (glm::length(*to - *from) < 1e-6f) return core::fail("--look-at: the same point as --eye");
    const glm::vec3 forward = glm::normalize(*to - *from);
    const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    camera.world = glm::inverse(glm::lookAt(*from, *to, up));
    camera.what = "--eye " + *eye + " --look-at " + *lookAt;
    return camera;
  }
  ecs::Entity entity = ecs::nullEntity;
  if (index) {
    if (*index < 0 || *index >= static_cast<long long>(loaded.cameras.size()))
      return core::fail("--camera: expected a camera index from 0 to ",
                        static_cast<long>(loaded.cameras.size()) - 1, " (the scene has ",
                        loaded.cameras.size(), " cameras), found \"", *index, "\"");
    entity = loaded.cameras[static_cast<std::size_t>(*index)];
    camera.what = "camera " + std::to_string(*index);
  } else {
    entity = scene::startCamera(loaded);
    camera.what =
        loaded.world.tryResource<scene::ActiveCamera>() ? "the active camera" : "camera 0";
  }
  if (!entity.isNull()) {
    const auto& component = loaded.world.get<scene::Camera>(entity);
    if (!choice.fovDeg) camera.verticalFovRad = component.verticalFovRad;
    camera.nearM = component.nearM;
    camera.world = loaded.world.get<scene::Transform>(entity).world;
    return camera;
  }
  // No camera anywhere: look at the bounds' centre from the front, slightly
  // above, far enough that the bounding sphere fits the vertical field.
  const scene::Aabb bounds = sceneBounds(loaded.world);
  if (bounds.isEmpty()) return core::fail("--scene: nothing to draw and no camera");
  const float radius = std::max(0.5f * glm::length(bounds.size()), 1e-3f);
  const float distance = radius / std::sin(0.5f * camera.verticalFovRad);
  const glm::vec3 center = bounds.center();
  const glm::vec3 from = center + distance * glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
  camera.world = glm::inverse(glm::lookAt(from, center, glm::vec3(0, 1, 0)));
  camera.nearM = std::max(distance - radius, radius * 1e-3f) * 0.5f;
  camera.what = "a camera framing the bounds";
  return camera;
}

ChosenCamera sceneCamera(LoadedScene& loaded, std::size_t index) {
  const ecs::Entity entity = loaded.cameras.at(index);
  const auto& component = loaded.world.get<scene::Camera>(entity);
  ChosenCamera camera;
  camera.verticalFovRad = component.verticalFovRad;
  camera.nearM = component.nearM;
  camera.world = loaded.world.get<scene::Transform>(entity).world;
  camera.what = "camera " + std::to_string(index);
  return camera;
}

}  // namespace fovea::tools
