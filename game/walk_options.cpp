#include "game/walk_options.hpp"

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/gpu/shader_source.hpp"
#include "game/soak_schedule.hpp"
#include "game/walk_scene.hpp"

namespace fovea::game {
namespace {

std::string shortNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The checks that join several options: what a headless tour needs.
core::Result<void> checkHeadless(const WalkOptions& options) {
  if (options.out.empty()) return core::fail("--headless needs --out DIR");
  if (!options.camera) return core::fail("--headless needs --camera PATH (e.g. tour)");
  if (options.frames < 1) return core::fail("--headless needs --frames N with N ≥ 1");
  if (options.gaze == "mouse")
    return core::fail("--gaze mouse needs a window; headless takes synthetic or trace:FILE");
  if (options.script) return core::fail("--script drives the window; not with --headless");
  // Flicker is what changes between frames where nothing but the gaze moved:
  // on a moving camera every pixel changes and the figure would mean nothing.
  if (options.flicker && !options.stillCamera)
    return core::fail(
        "--flicker measures frame-to-frame change with the camera still; add --still");
  if (options.flicker && options.frames < 2)
    return core::fail("--flicker needs --frames N with N ≥ 2 (frame t is compared with t − 1)");
  return {};
}

// The soak run's checks (game/soak_run.hpp, game/soak_schedule.hpp).
core::Result<void> checkSoak(const WalkOptions& options) {
  if (options.out.empty()) return core::fail("--soak needs --out DIR (for soak.txt)");
  if (options.camera)
    return core::fail("--soak rides every camera path of the scene; leave out --camera");
  if (options.stillCamera || options.flicker || options.script)
    return core::fail("--soak runs alone: not with --still, --flicker or --script");
  const int cycle = kSoakCycleFrames;
  if (options.soakBaseline < cycle || options.soakBaseline % cycle != 0)
    return core::fail("--soak-baseline: expected a multiple of ", cycle,
                      " (the soak's cycle: every AO cell, then the checkpoint block), found ",
                      options.soakBaseline);
  if (options.frames <= options.soakBaseline || options.frames % cycle != 0)
    return core::fail("--frames: the soak needs a multiple of ", cycle, " above --soak-baseline ",
                      options.soakBaseline, ", found ", options.frames);
  if (options.trackerEvery < 3)
    return core::fail("--tracker-every: expected at least 3 frames, found ", options.trackerEvery);
  return {};
}

// An option whose text `read` (engine/ao/ao_choice.hpp) turns into `target`:
// the same values and messages as a scene file's "ao" and `fovea render`.
template <typename Value, typename Read>
CLI::Option* addAoOption(CLI::App& app, const std::string& name, std::optional<Value>& target,
                         Read read, const std::string& description, const std::string& typeName) {
  return app
      .add_option(
          name,
          [&target, read, name](const CLI::results_t& texts) {
            auto value = read(texts.back());
            if (!value) throw CLI::ValidationError(name, value.error().message);
            target = *value;
            return true;
          },
          description)
      ->type_name(typeName);
}

}  // namespace

passes::GdSsaoSettings walkAoSettings(const WalkOptions& options, const ao::AoChoice& sceneChoice) {
  passes::GdSsaoSettings settings;
  settings.mode = options.ao;
  passes::applyAoChoice(settings, sceneChoice);
  passes::applyAoChoice(settings, options.aoChoice);
  return settings;
}

core::Result<foveation::DisplayGeometry> walkDisplay(const WalkOptions& options,
                                                     const scene::SceneDisplay& d,
                                                     glm::ivec2 renderPx) {
  if (options.display) return foveation::DisplayGeometry::parse(*options.display, renderPx);
  return foveation::DisplayGeometry::make(d.widthCm, d.heightCm, d.distanceCm, d.resolutionPx,
                                          renderPx, "the scene's display");
}

core::Result<WalkCommandLine> parseWalkCommandLine(int argc, char** argv) {
  CLI::App app{
      "fovea-walk: walk the cathedral with gaze-dependent AO in a window, or (--headless) "
      "render a camera path through EGL with a per-frame CSV (docs/game.md)",
      "fovea-walk"};
  WalkCommandLine parsed;
  WalkOptions& options = parsed.options;
  // Defaults that depend on --headless are filled in after parsing.
  std::optional<std::string> gaze;
  std::optional<int> frames;
  std::optional<double> fps;
  std::string ao = "gaze";
  bool noVsync = false;
  options.scene = gpu::shaderRoot().parent_path() / "assets/scenes/cathedral.json";
  options.buildDir = defaultBuildDir();
  app.option_defaults()->always_capture_default();
  app.add_option("--scene", options.scene, "the scene description")->type_name("S.json");
  app.add_option("--gaze", gaze, "the gaze device (default: mouse, headless: synthetic)")
      ->type_name("mouse|trace:F|synthetic[:SEED]|opengaze[:H:P]|pupil[...]");
  app.add_option("--camera", options.camera, "ride a camera path or sit at a scene camera")
      ->type_name("PATH|CAMERA");
  app.add_option("--ao", ao,
                 "ambient occlusion: none, full-frame SSAO, GD-SSAO or GD-SSAO on rate tiles")
      ->type_name(passes::aoModeNames("|"))
      ->check([](const std::string& text) {
        return passes::parseAoMode(text)
                   ? std::string()
                   : "expected off, full, gaze or multirate, found \"" + text + "\"";
      });
  const passes::GdSsaoSettings aoDefaults;
  addAoOption(
      app, "--ao-estimator", options.aoChoice.estimator,
      [](const std::string& text) { return ao::readAoEstimator(text); },
      std::string("what estimates the AO (default: the scene's, else ") +
          ao::aoEstimatorName(ao::defaultAoEstimator) + "; E cycles it)",
      ao::aoEstimatorNames("|", "|"));
  addAoOption(
      app, "--ao-radius", options.aoChoice.radiusM,
      [](const std::string& text) { return ao::readAoRadiusM(text); },
      "the AO radius in metres (default: the scene's, else " + shortNumber(aoDefaults.radiusM) +
          ")",
      "M");
  addAoOption(
      app, "--ao-intensity", options.aoChoice.intensity,
      [](const std::string& text) { return ao::readAoIntensity(text); },
      "the exponent on AO where lighting applies it: 1 as estimated, 0 none (default: the "
      "scene's, else " +
          shortNumber(aoDefaults.intensity) + ")",
      "K");
  app.add_option("--width", options.size.x, "window or frame width")
      ->type_name("W")
      ->check(CLI::Range(16, 8192));
  app.add_option("--height", options.size.y, "window or frame height")
      ->type_name("H")
      ->check(CLI::Range(16, 8192));
  app.add_option("--display", options.display,
                 "the viewer's display: paper, or its size and distance in cm (default: the "
                 "scene's)")
      ->type_name("paper|W,H,D")
      ->check([](const std::string& text) {
        auto display = foveation::DisplayGeometry::parse(text, {1280, 720});
        // CLI11 names the option: the message without parse's own "--display: ".
        return display ? std::string() : display.error().message.substr(std::strlen("--display: "));
      });
  app.add_flag("--fullscreen", options.fullscreen, "a fullscreen window");
  app.add_flag("--no-vsync", noVsync, "present without waiting for vertical sync");
  app.add_option("--frames", frames, "frames to run (default: until closed; headless: 120)")
      ->type_name("N")
      ->check(CLI::Range(0, 1000000));
  app.add_option("--script", options.script, "scripted input for the window (docs/game.md)")
      ->type_name("F");
  app.add_option("--out", options.out, "where screenshots, frames and the CSV go")
      ->type_name("DIR");
  app.add_option("--build-dir", options.buildDir, "the build tree holding assets/cathedral.glb")
      ->type_name("DIR");
  app.add_flag("--headless", options.headless,
               "render --camera's path through EGL, no window (needs --frames and --out)");
  app.add_option("--every", options.every, "headless: write every K-th frame as PNG")
      ->type_name("K")
      ->check(CLI::Range(1, 1000000));
  app.add_flag("--still", options.stillCamera,
               "headless: the camera and the scene hold still at the path's start, the gaze moves");
  app.add_option("--fps", fps, "headless --still: frames per second of gaze time (default 30)")
      ->type_name("HZ")
      ->check(CLI::Range(1.0, 1000.0));
  app.add_flag("--flicker", options.flicker,
               "headless --still: the JND of each frame against the one before, for full-32 and "
               "GD-SSAO at s = 1, 1.5, 2 (flicker.csv, flicker.txt)");
  app.add_flag("--soak", options.soak,
               "headless: every AO cell and camera path with a loopback tracker killed every "
               "--tracker-every frames; fails if GL objects or memory grow (soak.txt; default "
               "10000 frames at 160x90)");
  app.add_option("--soak-baseline", options.soakBaseline,
                 "--soak: the frame whose memory and GL objects the last frame's must match")
      ->type_name("N");
  app.add_option("--tracker-every", options.trackerEvery,
                 "--soak: kill the fake tracker every N frames (it comes back 30 frames later)")
      ->type_name("N");
  std::optional<std::filesystem::path> trackerExe;
  app.add_option("--tracker-exe", trackerExe,
                 "--soak: the fovea binary whose fake-tracker serves the gaze (default: "
                 "<build dir>/tools/fovea)")
      ->type_name("FILE");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    parsed.help = app.help();
    return parsed;
  } catch (const CLI::ParseError& error) {
    return core::fail(error.what(), " (see `fovea-walk --help`)");
  }
  options.vsync = !noVsync;
  options.buildDir = std::filesystem::absolute(options.buildDir);
  if (options.soak) {
    if (gaze)
      return core::fail("--soak serves its own gaze (fovea fake-tracker); leave out --gaze");
    options.headless = true;
    if (!frames) frames = 10000;
    if (app.count("--width") == 0) options.size.x = 160;
    if (app.count("--height") == 0) options.size.y = 90;
    options.trackerExe = trackerExe.value_or(options.buildDir / "tools/fovea");
    gaze = "opengaze";  // replaced by the tracker's port when it listens
  }
  options.gaze = gaze.value_or(options.headless ? "synthetic" : "mouse");
  options.frames = frames.value_or(options.headless ? 120 : 0);
  options.ao = *passes::parseAoMode(ao);
  if (fps && !options.stillCamera)
    return core::fail(
        "--fps sets the still camera's frame rate (add --still); the moving tour "
        "spreads --frames over the path");
  options.stillFps = fps.value_or(options.stillFps);
  if (!options.headless && (options.stillCamera || options.flicker))
    return core::fail("--still and --flicker belong to the headless tour; add --headless");
  if (options.soak) {
    if (auto ok = checkSoak(options); !ok) return std::unexpected(ok.error());
  } else if (options.headless) {
    if (auto ok = checkHeadless(options); !ok) return std::unexpected(ok.error());
  }
  return parsed;
}

}  // namespace fovea::game
