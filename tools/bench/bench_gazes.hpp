#pragma once
// Where `fovea bench` points GD-SSAO (--gaze): fixed points — center, and
// corners (10% in from each edge) — or trace:FILE, a recorded gaze trace
// (engine/gaze/trace_file.hpp) replayed through the engine's gaze filter and
// fovea widening, as a player's frames would see it; or observer[:SEED],
// the still-camera sequence: the synthetic observer's fixations and
// saccades (gaze/synthetic_observer.hpp, seed 1 by default) sampled at
// 250 Hz and replayed the same way, one frame every 1/30 s, so temporal
// methods meet the gaze moving as it would at 30 frames per second.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/fovea_gaze.hpp"
#include "engine/gaze/trace_file.hpp"

namespace fovea::tools {

// One item of --gaze, read once for the whole run: its trace files are read
// and checked here, before any work starts.
struct GazeChoice {
  std::string item;                      // "center", "corners", "trace:FILE" or "observer:SEED"
  std::optional<gaze::GazeTrace> trace;  // for trace:FILE, at least one valid sample
  std::optional<std::uint64_t> observerSeed;  // for observer[:SEED]
};

core::Result<std::vector<GazeChoice>> readGazeChoices(const std::string& text);

struct BenchGaze {
  std::string name;  // "center", "corner-tl", …, "trace-<file stem>"
  // Where the errors are measured: the fixed point, or for a trace the
  // filtered gaze of the last frame (the frame whose AO is read back).
  glm::dvec2 px{0.0};
  // A trace's gaze for each frame rendered (warm-up included); empty for a
  // fixed point.
  std::vector<foveation::FoveaGaze> path;
};

// The gazes of one view; `display` renders at the view's size. A trace is
// sampled at `frames` evenly spaced times from its first sample to its last,
// its positions rescaled from the size it was recorded at to the display's;
// an observer's trace is made on `display` for frames / 30 s.
std::vector<BenchGaze> placeGazes(const std::vector<GazeChoice>& choices,
                                  const foveation::DisplayGeometry& display, int frames);

// The synthetic observer's samples over `seconds` on `display`, as a trace.
gaze::GazeTrace observerTrace(std::uint64_t seed, const foveation::DisplayGeometry& display,
                              double seconds);

// The frame-by-frame gaze of a trace, as placeGazes replays it.
std::vector<foveation::FoveaGaze> replayGazeTrace(gaze::GazeTrace trace, const std::string& name,
                                                  const foveation::DisplayGeometry& display,
                                                  int frames);

}  // namespace fovea::tools
