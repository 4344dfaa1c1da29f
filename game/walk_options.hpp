#pragma once
// fovea-walk's command line, parsed once for the window and the headless tour.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/passes/gd_ssao.hpp"

namespace fovea::game {

struct WalkOptions {
  std::filesystem::path scene;        // default: assets/scenes/cathedral.json of the source tree
  std::filesystem::path buildDir;     // where ${build}/assets lives
  std::string gaze = "mouse";         // a gaze device string (engine/gaze/device_spec.hpp)
  std::optional<std::string> camera;  // a camera path or camera name; none: walking
  passes::AoMode ao = passes::AoMode::gaze;
  glm::ivec2 size{1280, 720};
  bool headless = false;
  bool fullscreen = false;
  bool vsync = true;
  int frames = 0;  // 0: until closed (window); the tour needs one or more
  std::filesystem::path out;
  int every = 10;  // headless: write every k-th frame as PNG
  // Window: a scripted input file for tests and demos (see docs/game.md).
  std::optional<std::filesystem::path> script;
};

inline constexpr const char* kWalkUsage =
    "usage: fovea-walk [--scene S.json] [--gaze mouse|trace:F|synthetic[:SEED]|opengaze[:H:P]|"
    "pupil[...]] [--camera PATH|CAMERA] [--ao off|full|gaze] [--width W --height H] "
    "[--fullscreen] [--no-vsync] [--frames N] [--script F] [--out DIR] [--build-dir DIR]\n"
    "       fovea-walk --headless --camera tour --gaze synthetic|trace:F --frames N "
    "[--width W --height H] --out DIR [--every K]";

core::Result<WalkOptions> parseWalkOptions(int argc, char** argv);

}  // namespace fovea::game
