#pragma once
// Loading a scene for a program (fovea render, aoref, bench, fovea-walk): a
// scene description (.json) instantiated into a World, or a bare glTF file,
// with its cameras, camera paths, display, render features and AO choice. The one place
// that sets the scene files' placeholders (docs/scene-files.md), so every
// program understands the same files.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/camera_path.hpp"
#include "engine/core/result.hpp"
#include "engine/ecs/entity.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/scene_description.hpp"

namespace fovea::scene {

struct LoadedScene {
  ecs::World world;
  SceneAssets assets;
  std::string name;  // the file's "name", else the file's stem
  // A scene file's cameras in its order; a bare glTF's camera nodes.
  std::vector<ecs::Entity> cameras;
  // A scene file's camera paths; a closed one (last key where the first is)
  // loops at constant speed, e.g. an orbit.
  std::vector<anim::CameraPath> paths;
  SceneDisplay display;                    // the paper's unless the scene says otherwise
  std::optional<glm::vec2> defaultGazePx;  // in the display's resolution
  // Render features: a scene file lists the ones it needs; a bare glTF gets all.
  bool textured = true;
  bool specular = true;
  // A scene file's "ao" (estimator, radius, intensity); a bare glTF chooses none.
  ao::AoChoice ao;
  // A scene file's "look" (exposure, ambient, sky); a bare glTF's is empty.
  SceneLook look;
  bool bareGltf = false;
};

// The camera a program starts from: the ActiveCamera resource's, else the
// first of `cameras`, else the null entity.
ecs::Entity startCamera(LoadedScene& scene);

// The build tree holding generated assets, for programs that live one folder
// below it (<build>/tools/fovea, <build>/game/fovea-walk): the folder above
// the executable's.
std::filesystem::path defaultBuildDir();

// The scene's camera paths; a closed one (last key where the first is)
// loops. Errors name `sceneFile` and the path's index.
core::Result<std::vector<anim::CameraPath>> makeCameraPaths(const SceneDescription& scene,
                                                            const std::filesystem::path& sceneFile);

// A scene description (.json) or a bare .gltf/.glb into `out` (fresh), world
// transforms and bounds updated. In a scene file ${build} stands for
// `buildDir`, ${source} for the repository fovea was built from and
// ${scene_dir} for the file's folder. Errors name the file and the place.
core::Result<void> loadScene(const std::filesystem::path& file,
                             const std::filesystem::path& buildDir, LoadedScene& out);

}  // namespace fovea::scene
