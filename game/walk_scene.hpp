#pragma once
// The walkthrough's scene: the engine's loaded scene
// (engine/scene/scene_file.hpp) from a scene description, and its cameras as
// the poses the walker and the camera director start from.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/anim/camera_pose.hpp"
#include "engine/core/result.hpp"
#include "engine/scene/scene_file.hpp"

namespace fovea::game {

using scene::defaultBuildDir;

struct NamedCamera {
  std::string name;
  anim::CameraPose pose;
  float verticalFovRad = 1.0471976f;
  float nearM = 0.05f;
};

// A scene description (.json) only: the walkthrough plays its cameras and
// camera paths.
core::Result<void> loadWalkScene(const std::filesystem::path& file,
                                 const std::filesystem::path& buildDir, scene::LoadedScene& out);

// The scene's cameras in its order. A scene file's cameras are roots, so
// their Transform is their pose.
std::vector<NamedCamera> namedCameras(const scene::LoadedScene& scene);

}  // namespace fovea::game
