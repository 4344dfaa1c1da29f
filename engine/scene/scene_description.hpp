#pragma once
// Scene description files (assets/scenes/*.json): which glTF files to load
// and where, extra lights, cameras and camera paths, the default gaze and
// display geometry, the render features the scene needs, and its AO
// (estimator, radius, intensity). The keys are
// documented in docs/scene-files.md; unknown keys and wrong types are errors
// naming the file and the key.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/anim/camera_keyframe.hpp"
#include "engine/ao/ao_choice.hpp"
#include "engine/core/result.hpp"
#include "engine/scene/light.hpp"

namespace fovea::scene {

// What ${build} and ${source} stand for in file names (${scene_dir} is the
// scene file's folder). Programs do not fill this in: loadSceneDescription
// (and loadScene, engine/scene/scene_file.hpp) does; tests parsing JSON from
// memory give their own.
struct ScenePlaceholders {
  std::filesystem::path buildDir;
  std::filesystem::path sourceDir;
};

struct SceneGltf {
  std::string fileAsWritten;   // e.g. "${build}/assets/cathedral.glb"
  std::filesystem::path file;  // placeholders expanded, relative to the scene file's folder
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 scale{1.0f};
  std::string missingHint;  // shown when the file does not exist (how to make or fetch it)
};

struct SceneLight {
  std::string name;
  Light light;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit; directional and spot lights
};

struct SceneCamera {
  std::string name;
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // camera looks down its −Z
  float verticalFovRad = 1.0471976f;              // 60°
  float nearM = 0.05f;
};

struct CameraPathDescription {
  std::string name;
  std::vector<anim::CameraKeyframe> keyframes;  // strictly increasing time
};

struct SceneDisplay {
  float widthCm = 51.0f;  // the paper's setup
  float heightCm = 28.5f;
  float distanceCm = 65.0f;
  glm::ivec2 resolutionPx{1280, 720};
};

// Render features a scene needs; the renderer leaves out the others.
struct SceneFeatures {
  bool textured = false;  // sample base-colour textures
  bool specular = false;  // specular term in the lighting pass
};

// "look": how the frame is exposed and what lights what the lights miss.
// Each key is optional; what is absent stays the program's default
// (passes::CompositeSettings, passes::LightingSettings).
struct SceneLook {
  std::optional<float> exposure;         // "exposure": a number > 0; "auto" (or absent): automatic
  std::optional<float> autoExposureKey;  // "auto_exposure_key": in (0, 1]
  std::optional<glm::vec3> ambient;      // "ambient": radiance, a number or [r, g, b], >= 0
  std::optional<glm::vec3> skyColor;     // "sky_color": [r, g, b] radiance, >= 0
};

struct SceneDescription {
  std::string name;
  std::string description;
  std::vector<SceneGltf> gltf;
  std::vector<SceneLight> lights;
  std::vector<SceneCamera> cameras;
  std::string activeCamera;  // a camera name; empty: the first camera
  std::vector<CameraPathDescription> cameraPaths;
  SceneDisplay display;
  std::optional<glm::vec2> defaultGazePx;  // window pixels, top-left origin; none: centre
  SceneFeatures features;
  // "ao": {"estimator", "radius_m", "intensity"}; what is absent stays the
  // program's (passes::applyAoChoice).
  ao::AoChoice ao;
  SceneLook look;
};

// `file` names the JSON in messages; its folder (made absolute) is ${scene_dir}
// and the base of relative file names.
core::Result<SceneDescription> parseSceneDescription(std::string_view json,
                                                     const std::filesystem::path& file,
                                                     const ScenePlaceholders& placeholders);
// Reads and parses `file` with every placeholder set: ${build} = `buildDir`,
// ${source} = the repository fovea was built from, ${scene_dir} = the file's
// folder.
core::Result<SceneDescription> loadSceneDescription(const std::filesystem::path& file,
                                                    const std::filesystem::path& buildDir);

// What ${source} stands for: core::dataDir(), the repository fovea was built
// from (an installed fovea: <prefix>/share/fovea).
std::filesystem::path sourceDir();

// Expands ${build}, ${source} and ${scene_dir}; a relative result is taken
// relative to `sceneDir`. An unknown ${name} is an error.
core::Result<std::filesystem::path> expandScenePath(std::string_view text,
                                                    const std::filesystem::path& sceneDir,
                                                    const ScenePlaceholders& placeholders);

// Ok when every glTF file exists; otherwise names the first missing one and
// adds its missingHint ("the dragon scene is unavailable: ...").
core::Result<void> checkSceneFilesExist(const SceneDescription& scene,
                                        const std::filesystem::path& sceneFile);

}  // namespace fovea::scene
