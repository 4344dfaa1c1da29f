#pragma once
// Loading a scene and choosing its camera for the headless commands (render,
// aoref, bench): one place for the options they share (--scene, --camera,
// --eye/--look-at, --fov, --build-dir).
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/scene_description.hpp"

namespace fovea::tools {

// The build tree holding generated assets: --build-dir, else the folder
// above the one this executable lives in (<build>/tools/fovea).
std::filesystem::path defaultBuildDir();

struct LoadedScene {
  ecs::World world;
  scene::SceneAssets assets;
  std::vector<ecs::Entity> cameras;
  bool textured = true;
  bool specular = true;
  bool bareGltf = false;
  std::string name;
  scene::SceneDisplay display;             // the paper's unless the scene says otherwise
  std::optional<glm::vec2> defaultGazePx;  // in the display's resolution
};

// A scene description (.json) or a bare .gltf/.glb, transforms and bounds updated.
core::Result<void> loadScene(const std::filesystem::path& file,
                             const std::filesystem::path& buildDir, LoadedScene& out);

struct ChosenCamera {
  glm::mat4 world{1.0f};
  float verticalFovRad = std::numbers::pi_v<float> / 3.0f;
  float nearM = 0.05f;
  std::string what;
};

// The camera options as given (tools/bench/scene_options.hpp declares them).
struct CameraChoice {
  std::optional<long long> index;          // --camera N
  std::optional<std::string> eye, lookAt;  // --eye X,Y,Z --look-at X,Y,Z, as typed
  std::optional<double> fovDeg;            // --fov DEG
};

// --camera N, --eye/--look-at, --fov; else the active camera, camera 0, or
// one framing the scene's bounds.
core::Result<ChosenCamera> chooseCamera(const CameraChoice& choice, LoadedScene& loaded);
// Scene camera `index` (the scene must have it).
ChosenCamera sceneCamera(LoadedScene& loaded, std::size_t index);

}  // namespace fovea::tools
