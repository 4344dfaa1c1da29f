#pragma once
// fovea-walk's command line, parsed once for the window and the headless tour.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/scene/scene_description.hpp"

namespace fovea::game {

struct WalkOptions {
  std::filesystem::path scene;        // default: assets/scenes/cathedral.json of the source tree
  std::filesystem::path buildDir;     // where ${build}/assets lives
  std::string gaze = "mouse";         // a gaze device string (engine/gaze/device_spec.hpp)
  std::optional<std::string> camera;  // a camera path or camera name; none: walking
  passes::AoMode ao = passes::AoMode::gaze;
  // --ao-estimator, --ao-radius, --ao-intensity: over the scene file's "ao".
  ao::AoChoice aoChoice;
  glm::ivec2 size{1280, 720};
  // --display: "paper" or "W,H,D" in cm (native resolution = the render
  // size) over the scene's display, e.g. a player's own monitor.
  std::optional<std::string> display;
  bool headless = false;
  bool fullscreen = false;
  bool vsync = true;
  int frames = 0;  // 0: until closed (window); the tour needs one or more
  std::filesystem::path out;
  int every = 10;  // headless: write every k-th frame as PNG
  // Headless: the camera at the path's first pose and the scene held still,
  // the gaze moving at stillFps frames a second (game/tour_stage.hpp).
  bool stillCamera = false;
  double stillFps = 30.0;
  // Headless, still: measure flicker (game/flicker_tour.hpp) instead of timing full vs gaze.
  bool flicker = false;
  // Window: a scripted input file for tests and demos (see docs/game.md).
  std::optional<std::filesystem::path> script;
  // --soak (game/soak_run.hpp): headless, every AO cell and camera path, the
  // tracker killed every trackerEvery frames; the live GL objects and the
  // resident memory after frame soakBaseline compared with the last frame's.
  bool soak = false;
  int soakBaseline = 1000;
  int trackerEvery = 500;
  std::filesystem::path trackerExe;  // default: <build dir>/tools/fovea
};

// The command line read (by CLI11): the options to run with, unless --help
// was asked for; then `help` holds the text to print, and the exit code is 0.
struct WalkCommandLine {
  WalkOptions options;
  std::optional<std::string> help;
};

// Errors name the option, what was found and what was expected.
core::Result<WalkCommandLine> parseWalkCommandLine(int argc, char** argv);

// The AO the walk starts with: --ao's mode, then the scene's choice
// (`sceneChoice`, its file's "ao"), then the command line's, over the node's
// defaults. The window's toggles and HUD change it from there.
passes::GdSsaoSettings walkAoSettings(const WalkOptions& options, const ao::AoChoice& sceneChoice);

// The viewer's display at `renderPx`: --display, else the scene's.
core::Result<foveation::DisplayGeometry> walkDisplay(const WalkOptions& options,
                                                     const scene::SceneDisplay& sceneDisplay,
                                                     glm::ivec2 renderPx);

}  // namespace fovea::game
