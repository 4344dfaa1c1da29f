#include "game/walk_options.hpp"

#include <cmath>
#include <cstdlib>
#include <vector>

#include "engine/gpu/shader_source.hpp"
#include "game/walk_scene.hpp"
#include "tools/cli.hpp"

namespace fovea::game {
namespace {

core::Result<int> wholeNumber(const cli::Args& args, const std::string& key, int fallback,
                              int minimum, int maximum) {
  const auto text = args.value(key);
  if (!text) return fallback;
  char* end = nullptr;
  const long n = std::strtol(text->c_str(), &end, 10);
  if (end == text->c_str() || *end != '\0' || n < minimum || n > maximum)
    return core::fail("--", key, ": expected a whole number from ", minimum, " to ", maximum,
                      ", found \"", *text, "\"");
  return static_cast<int>(n);
}

}  // namespace

core::Result<WalkOptions> parseWalkOptions(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  auto args = cli::Args::parse("fovea-walk", words, {"headless", "fullscreen", "no-vsync", "help"});
  if (!args) return std::unexpected(args.error());
  if (args->flag("help")) return core::fail(kWalkUsage);
  if (!args->positional().empty())
    return core::fail("unexpected argument \"", args->positional().front(), "\"\n", kWalkUsage);
  WalkOptions options;
  options.headless = args->flag("headless");
  options.fullscreen = args->flag("fullscreen");
  options.vsync = !args->flag("no-vsync");
  options.scene = args->valueOr(
      "scene", (gpu::shaderRoot().parent_path() / "assets/scenes/cathedral.json").string());
  options.buildDir =
      std::filesystem::absolute(args->valueOr("build-dir", defaultBuildDir().string()));
  options.gaze = args->valueOr("gaze", options.headless ? "synthetic" : "mouse");
  options.camera = args->value("camera");
  const std::string ao = args->valueOr("ao", "gaze");
  const auto mode = passes::parseAoMode(ao);
  if (!mode) return core::fail("--ao: expected off, full or gaze, found \"", ao, "\"");
  options.ao = *mode;
  auto width = wholeNumber(*args, "width", 1280, 16, 8192);
  if (!width) return std::unexpected(width.error());
  auto height = wholeNumber(*args, "height", 720, 16, 8192);
  if (!height) return std::unexpected(height.error());
  options.size = {*width, *height};
  auto frames = wholeNumber(*args, "frames", options.headless ? 120 : 0, 0, 1000000);
  if (!frames) return std::unexpected(frames.error());
  options.frames = *frames;
  auto every = wholeNumber(*args, "every", 10, 1, 1000000);
  if (!every) return std::unexpected(every.error());
  options.every = *every;
  if (auto out = args->value("out")) options.out = *out;
  if (auto script = args->value("script")) options.script = std::filesystem::path(*script);
  if (auto used = args->checkAllUsed(); !used) return std::unexpected(used.error());
  if (options.headless) {
    if (options.out.empty()) return core::fail("--headless needs --out DIR");
    if (!options.camera) return core::fail("--headless needs --camera PATH (e.g. tour)");
    if (options.frames < 1) return core::fail("--headless needs --frames N with N ≥ 1");
    if (options.gaze == "mouse")
      return core::fail("--gaze mouse needs a window; headless takes synthetic or trace:FILE");
    if (options.script) return core::fail("--script drives the window; not with --headless");
  }
  return options;
}

}  // namespace fovea::game
