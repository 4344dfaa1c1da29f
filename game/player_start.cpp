#include "game/player_start.hpp"

#include "engine/scene/scene_file.hpp"

namespace fovea::game {
namespace {

// `cameras` are namedCameras(scene), in the order of scene.cameras.
const NamedCamera* activeCamera(scene::LoadedScene& scene,
                                const std::vector<NamedCamera>& cameras) {
  const ecs::Entity start = scene::startCamera(scene);
  for (std::size_t i = 0; i < cameras.size(); ++i)
    if (scene.cameras[i] == start) return &cameras[i];
  return cameras.empty() ? nullptr : &cameras.front();
}

core::Result<Walker> settledWalker(const NamedCamera& camera, const CollisionMesh& collision) {
  Walker walker = Walker::fromPose(camera.pose);
  if (auto settled = walker.settle(collision); !settled)
    return core::fail("camera \"", camera.name, "\": ", settled.error().message);
  return walker;
}

core::Result<void> startOn(const scene::LoadedScene& scene, const std::vector<NamedCamera>& cameras,
                           const std::string& name, Player& player) {
  for (std::size_t i = 0; i < scene.paths.size(); ++i)
    if (scene.paths[i].name() == name) {
      player.director.cut(static_cast<int>(i) + 1, 0.0);
      return {};
    }
  for (const NamedCamera& camera : cameras)
    if (camera.name == name) {
      auto walker = settledWalker(camera, player.collision);
      if (!walker) return std::unexpected(walker.error());
      player.walker = *walker;
      return {};
    }
  return core::fail("--camera: no camera path or camera \"", name, "\"");
}

}  // namespace

core::Result<Player> startPlayer(scene::LoadedScene& scene,
                                 const std::optional<std::string>& camera) {
  const std::vector<NamedCamera> cameras = namedCameras(scene);
  const NamedCamera* active = activeCamera(scene, cameras);
  const NamedCamera lens =
      active ? *active : NamedCamera{"origin", {glm::vec3(0, 1.7f, 0), glm::quat(1, 0, 0, 0)}};
  CollisionMesh collision = CollisionMesh::fromWorld(scene.world, scene.assets);
  auto walker = settledWalker(lens, collision);
  if (!walker) return std::unexpected(walker.error());
  Player player{lens, std::move(collision), *walker, CameraDirector(scene.paths)};
  if (camera)
    if (auto started = startOn(scene, cameras, *camera, player); !started)
      return std::unexpected(started.error());
  return player;
}

}  // namespace fovea::game
