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
#include "tools/cli.hpp"

namespace fovea::tools {

core::Result<glm::vec3> parseVec3(const std::string& text, const std::string& option);
core::Result<double> parsePositive(const std::string& text, const std::string& option,
                                   double maximum);

// --NAME as a whole number from 1 to 2^20, `fallback` when absent.
core::Result<int> wholeNumberOption(const cli::Args& args, const std::string& name, int fallback);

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

// --camera N, --eye/--look-at, --fov; else the active camera, camera 0, or
// one framing the scene's bounds.
core::Result<ChosenCamera> chooseCamera(const cli::Args& args, LoadedScene& loaded);
// Scene camera `index` (the scene must have it).
ChosenCamera sceneCamera(LoadedScene& loaded, std::size_t index);

}  // namespace fovea::tools
