#include "game/walk_scene.hpp"

#include "engine/scene/camera.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::game {

core::Result<void> loadWalkScene(const std::filesystem::path& file,
                                 const std::filesystem::path& buildDir, scene::LoadedScene& out) {
  if (file.extension() != ".json")
    return core::fail("--scene: ", file.string(), ": expected a scene description (.json)");
  return scene::loadScene(file, buildDir, out);
}

std::vector<NamedCamera> namedCameras(const scene::LoadedScene& scene) {
  std::vector<NamedCamera> cameras;
  for (const ecs::Entity e : scene.cameras) {
    const auto& transform = scene.world.get<scene::Transform>(e);
    const auto& camera = scene.world.get<scene::Camera>(e);
    cameras.push_back({scene.world.get<scene::NodeName>(e).value,
                       {transform.translation, transform.rotation},
                       camera.verticalFovRad,
                       camera.nearM});
  }
  return cameras;
}

}  // namespace fovea::game
