#pragma once
// The walkthrough's scene: a scene description instantiated into a World,
// with its cameras and its camera paths ready to play. Closed paths (last
// key where the first is) loop at constant speed, e.g. an orbit.
#include <filesystem>
#include <string>
#include <vector>

#include "engine/anim/camera_path.hpp"
#include "engine/core/result.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/scene_description.hpp"

namespace fovea::game {

struct NamedCamera {
  std::string name;
  anim::CameraPose pose;
  float verticalFovRad = 1.0471976f;
  float nearM = 0.05f;
};

struct WalkScene {
  ecs::World world;
  scene::SceneAssets assets;
  scene::SceneDescription description;
  std::vector<NamedCamera> cameras;
  std::vector<anim::CameraPath> paths;
};

// The build tree holding generated assets: the folder above the one this
// executable lives in (<build>/game/fovea-walk).
std::filesystem::path defaultBuildDir();

core::Result<void> loadWalkScene(const std::filesystem::path& file,
                                 const std::filesystem::path& buildDir, WalkScene& out);

}  // namespace fovea::game
