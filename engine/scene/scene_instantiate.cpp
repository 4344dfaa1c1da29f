#include "engine/scene/scene_instantiate.hpp"

#include <glm/gtx/quaternion.hpp>

#include "engine/ecs/world.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

// Rotation taking −Z (where lights shine) to `direction`.
glm::quat facing(const glm::vec3& direction) {
  return glm::rotation(glm::vec3(0.0f, 0.0f, -1.0f), glm::normalize(direction));
}

}  // namespace

core::Result<InstantiatedScene> instantiateScene(const SceneDescription& scene,
                                                 const std::filesystem::path& sceneFile,
                                                 ecs::World& world, SceneAssets& assets) {
  if (auto exist = checkSceneFilesExist(scene, sceneFile); !exist) {
    return std::unexpected(exist.error());
  }
  InstantiatedScene out;
  for (std::size_t i = 0; i < scene.gltf.size(); ++i) {
    const SceneGltf& g = scene.gltf[i];
    const ecs::Entity holder = world.create();
    Transform t;
    t.translation = g.translation;
    t.rotation = g.rotation;
    t.scale = g.scale;
    world.emplace<Transform>(holder, t);
    world.emplace<NodeName>(holder, g.file.filename().string());
    GltfImportOptions options;
    options.parent = holder;
    auto imported = importGltf(g.file, world, assets, options);
    if (!imported) {
      world.destroy(holder);
      return core::prefixed(imported.error(),
                            core::concat(sceneFile.string(), ": gltf[", i, "]: "));
    }
    out.gltfRoots.push_back(holder);
    out.triangleCount += imported->triangleCount;
    for (std::string& w : imported->warnings) out.warnings.push_back(std::move(w));
  }
  for (const SceneLight& l : scene.lights) {
    const ecs::Entity e = world.create();
    Transform t;
    t.translation = l.position;
    t.rotation = facing(l.direction);
    world.emplace<Transform>(e, t);
    world.emplace<NodeName>(e, l.name);
    world.emplace<Light>(e, l.light);
  }
  ecs::Entity active = ecs::nullEntity;
  for (const SceneCamera& c : scene.cameras) {
    const ecs::Entity e = world.create();
    Transform t;
    t.translation = c.position;
    t.rotation = c.orientation;
    world.emplace<Transform>(e, t);
    world.emplace<NodeName>(e, c.name);
    world.emplace<Camera>(e, c.verticalFovRad, c.nearM);
    out.cameras.push_back(e);
    // No active_camera given: the first camera.
    if ((scene.activeCamera.empty() && active.isNull()) || c.name == scene.activeCamera) active = e;
  }
  if (!active.isNull()) world.setResource(ActiveCamera{active});
  return out;
}

}  // namespace fovea::scene
