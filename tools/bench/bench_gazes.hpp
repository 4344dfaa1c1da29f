#pragma once
// Where `fovea bench` points GD-SSAO (--gaze): fixed points — center, and
// corners (10% in from each edge) — or trace:FILE, a recorded gaze trace
// (engine/gaze/trace_file.hpp) replayed through the engine's gaze filter and
// fovea widening, as a player's frames would see it.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/passes/composite_frame.hpp"

namespace fovea::tools {

struct BenchGaze {
  std::string name;  // "center", "corner-tl", …, "trace-<file stem>"
  // Where the errors are measured: the fixed point, or for a trace the
  // filtered gaze of the last frame (the frame whose AO is read back).
  glm::dvec2 px{0.0};
  // A trace's gaze for each frame rendered (warm-up included); empty for a
  // fixed point.
  std::vector<passes::FrameGaze> path;
};

// `display` renders at the bench's size. A trace is sampled at `frames`
// evenly spaced times from its first sample to its last, its positions
// rescaled from the size it was recorded at to the display's.
core::Result<std::vector<BenchGaze>> parseBenchGazes(const std::string& text,
                                                     const foveation::DisplayGeometry& display,
                                                     int frames);

// The frame-by-frame gaze of a trace file, as parseBenchGazes replays it.
core::Result<std::vector<passes::FrameGaze>> replayGazeTrace(
    const std::filesystem::path& file, const foveation::DisplayGeometry& display, int frames);

}  // namespace fovea::tools
