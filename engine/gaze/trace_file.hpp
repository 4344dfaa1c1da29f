#pragma once
// Gaze traces: a CSV of samples with a header naming the display, so a
// recording can be replayed exactly (numbers are written in the shortest
// form that reads back to the same double).
//
//   # fovea gaze trace v1
//   # display width_cm=51 height_cm=28.5 distance_cm=65 native=1920x1080 render=1280x720
//   time_s,x_px,y_px,valid
//   0,640,360,1
//   0.004,641.5,359.25,1
//
// time_s is seconds from the start of the recording, >= 0, never decreasing.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/gaze_sample.hpp"

namespace fovea::gaze {

struct TraceSample {
  double timeSec = 0.0;
  glm::dvec2 positionPx{};
  bool valid = false;
  bool operator==(const TraceSample&) const = default;
};

struct GazeTrace {
  foveation::DisplayGeometry display;
  std::vector<TraceSample> samples;
  bool operator==(const GazeTrace&) const = default;
};

std::string formatTrace(const GazeTrace& trace);
// `source` (usually the file name) starts every error message, with the line.
core::Result<GazeTrace> parseTrace(std::string_view text, std::string_view source);

core::Result<GazeTrace> readTraceFile(const std::filesystem::path& path);
// Atomic: a reader never sees half a recording.
core::Result<void> writeTraceFile(const std::filesystem::path& path, const GazeTrace& trace);

}  // namespace fovea::gaze
