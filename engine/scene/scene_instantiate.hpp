#pragma once
// Builds a World from a SceneDescription: each glTF under an entity carrying
// the transform the scene file gives it, the extra lights and cameras as
// entities, and the ActiveCamera resource. Camera paths are not turned into
// entities (engine/anim reads them from the description).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/scene/scene_description.hpp"

namespace fovea::ecs {
class World;
}

namespace fovea::scene {

struct SceneAssets;

struct InstantiatedScene {
  std::vector<ecs::Entity> gltfRoots;  // one holder entity per glTF entry
  std::vector<ecs::Entity> cameras;    // in the order of SceneDescription::cameras
  std::size_t triangleCount = 0;
  std::vector<std::string> warnings;
};

// `sceneFile` is only used in messages. Checks that every glTF file exists
// before importing anything (a missing one gives its missing_hint).
core::Result<InstantiatedScene> instantiateScene(const SceneDescription& scene,
                                                 const std::filesystem::path& sceneFile,
                                                 ecs::World& world, SceneAssets& assets);

}  // namespace fovea::scene
