#pragma once
// Choosing the camera of a loaded scene for the headless commands (render,
// aoref, bench): one place for the options they share (--camera,
// --eye/--look-at, --fov).
#include <filesystem>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/scene/scene_file.hpp"

namespace fovea::tools {

// Scenes are loaded by the engine (engine/scene/scene_file.hpp); the
// commands name its types plainly.
using scene::defaultBuildDir;
using scene::LoadedScene;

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
