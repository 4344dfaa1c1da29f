#pragma once
// The options of camera_choice.hpp that render and aoref share, declared on
// their CLI11 subcommands: the camera (--camera, --eye/--look-at, --fov)
// and the build tree (--build-dir).
#include <filesystem>

#include "tools/bench/camera_choice.hpp"

namespace CLI {
class App;
}

namespace fovea::tools {

void addCameraOptions(CLI::App& app, CameraChoice& choice);

// --build-dir DIR into `dir`, which holds defaultBuildDir() until given.
void addBuildDirOption(CLI::App& app, std::filesystem::path& dir);

}  // namespace fovea::tools
