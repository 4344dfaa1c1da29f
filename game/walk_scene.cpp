#include "game/walk_scene.hpp"

#include "engine/gpu/shader_source.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_instantiate.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::game {

namespace fs = std::filesystem;

fs::path defaultBuildDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : exe.parent_path().parent_path();
}

core::Result<void> loadWalkScene(const fs::path& file, const fs::path& buildDir, WalkScene& out) {
  if (file.extension() != ".json")
    return core::fail("--scene: ", file.string(), ": expected a scene description (.json)");
  if (!fs::exists(file)) return core::fail("--scene: ", file.string(), " does not exist");
  const scene::ScenePlaceholders placeholders{buildDir, gpu::shaderRoot().parent_path()};
  auto description = scene::loadSceneDescription(file, placeholders);
  if (!description) return std::unexpected(description.error());
  out.description = std::move(*description);
  auto instantiated = scene::instantiateScene(out.description, file, out.world, out.assets);
  if (!instantiated) return std::unexpected(instantiated.error());
  for (const scene::SceneCamera& camera : out.description.cameras)
    out.cameras.push_back(
        {camera.name, {camera.position, camera.orientation}, camera.verticalFovRad, camera.nearM});
  for (const auto& path : out.description.cameraPaths) {
    const auto& keys = path.keyframes;
    const bool closed =
        keys.size() > 2 && glm::distance(keys.front().position, keys.back().position) < 1e-3f;
    auto made = closed ? anim::CameraPath::create(path.name, keys, {0.0}, anim::PathEnd::loop)
                       : anim::CameraPath::create(path.name, keys);
    if (!made) return core::fail(file.string(), ": ", made.error().message);
    out.paths.push_back(std::move(*made));
  }
  scene::updateWorldTransforms(out.world);
  scene::updateWorldBounds(out.world);
  return {};
}

}  // namespace fovea::game
