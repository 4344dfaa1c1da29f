#include "engine/scene/scene_file.hpp"

#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_instantiate.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

namespace fs = std::filesystem;

core::Result<void> loadDescription(const fs::path& file, const fs::path& buildDir,
                                   LoadedScene& out) {
  auto description = loadSceneDescription(file, buildDir);
  if (!description) return std::unexpected(description.error());
  auto instantiated = instantiateScene(*description, file, out.world, out.assets);
  if (!instantiated) return std::unexpected(instantiated.error());
  out.name = description->name;
  out.cameras = instantiated->cameras;
  out.display = description->display;
  out.defaultGazePx = description->defaultGazePx;
  out.textured = description->features.textured;
  out.specular = description->features.specular;
  out.ao = description->ao;
  out.look = description->look;
  auto paths = makeCameraPaths(*description, file);
  if (!paths) return std::unexpected(paths.error());
  out.paths = std::move(*paths);
  return {};
}

core::Result<void> loadBareGltf(const fs::path& file, LoadedScene& out) {
  auto imported = importGltf(file, out.world, out.assets);
  if (!imported) return std::unexpected(imported.error());
  out.world.view<Camera>().each([&](ecs::Entity e, const Camera&) { out.cameras.push_back(e); });
  out.name = file.stem().string();
  out.bareGltf = true;
  return {};
}

}  // namespace

core::Result<std::vector<anim::CameraPath>> makeCameraPaths(const SceneDescription& scene,
                                                            const fs::path& sceneFile) {
  std::vector<anim::CameraPath> paths;
  for (std::size_t i = 0; i < scene.cameraPaths.size(); ++i) {
    const CameraPathDescription& path = scene.cameraPaths[i];
    const auto& keys = path.keyframes;
    const bool closed =
        keys.size() > 2 && glm::distance(keys.front().position, keys.back().position) < 1e-3f;
    auto made = closed ? anim::CameraPath::create(path.name, keys, {0.0}, anim::PathEnd::loop)
                       : anim::CameraPath::create(path.name, keys);
    if (!made)
      return core::fail(sceneFile.string(), ": camera_paths[", i, "]: ", made.error().message);
    paths.push_back(std::move(*made));
  }
  return paths;
}

fs::path defaultBuildDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::current_path() : exe.parent_path().parent_path();
}

core::Result<void> loadScene(const fs::path& file, const fs::path& buildDir, LoadedScene& out) {
  if (!fs::exists(file)) return core::fail(file.string(), ": the scene file does not exist");
  const std::string extension = file.extension().string();
  core::Result<void> loaded;
  if (extension == ".json") {
    loaded = loadDescription(file, buildDir, out);
  } else if (extension == ".gltf" || extension == ".glb") {
    loaded = loadBareGltf(file, out);
  } else {
    return core::fail(file.string(),
                      ": expected a scene description (.json) or a glTF file (.gltf, .glb), "
                      "found the extension \"",
                      extension, "\"");
  }
  if (!loaded) return loaded;
  updateWorldTransforms(out.world);
  updateWorldBounds(out.world);
  return {};
}

ecs::Entity startCamera(LoadedScene& scene) {
  if (const auto* active = scene.world.tryResource<ActiveCamera>()) return active->entity;
  return scene.cameras.empty() ? ecs::nullEntity : scene.cameras.front();
}

}  // namespace fovea::scene
