// fovea-walk: the walkthrough. A window to walk the cathedral with gaze-
// dependent AO, or (--headless) a camera path rendered through EGL with a
// per-frame CSV and a gaze / full summary. See docs/game.md.
#include <cstdio>

#include "engine/core/log.hpp"
#include "engine/gpu/debug.hpp"
#include "game/headless_tour.hpp"
#include "game/soak_run.hpp"
#include "game/walk_options.hpp"
#include "game/windowed_game.hpp"

int main(int argc, char** argv) {
  using namespace fovea;
  auto commandLine = game::parseWalkCommandLine(argc, argv);
  if (!commandLine) {
    std::fprintf(stderr, "fovea-walk: %s\n", commandLine.error().message.c_str());
    return 2;
  }
  if (commandLine->help) {
    std::fputs(commandLine->help->c_str(), stdout);
    return 0;
  }
  const game::WalkOptions& options = commandLine->options;
  const auto done = options.soak       ? game::runSoak(options)
                    : options.headless ? game::runHeadlessTour(options)
                                       : game::runWindowedGame(options);
  if (!done) std::fprintf(stderr, "fovea-walk: %s\n", done.error().message.c_str());
  return gpu::exitStatusAfterGlErrors("fovea-walk", done ? 0 : 1);
}
