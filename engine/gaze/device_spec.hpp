#pragma once
// Choosing a gaze device from one string (command line, settings file):
//   mouse | trace:FILE | synthetic[:SEED] | opengaze[:HOST:PORT] | pupil[:HOST:PORT[:SURFACE]]
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <variant>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gaze/gaze_device.hpp"
#include "engine/gaze/mouse_device.hpp"
#include "engine/gaze/synthetic_observer.hpp"

namespace fovea::gaze {

inline constexpr std::string_view kDeviceForms =
    "mouse, trace:FILE, synthetic[:SEED], opengaze[:HOST:PORT], pupil[:HOST:PORT[:SURFACE]]";

struct MouseSpec {};
struct TraceSpec {
  std::string path;
};
struct SyntheticSpec {
  std::uint64_t seed = 1;
};
struct OpenGazeSpec {
  std::string host = "127.0.0.1";
  int port = 4242;
};
struct PupilSpec {
  std::string host = "127.0.0.1";
  int port = 50020;
  std::string surface;  // empty: "gaze."
};
using GazeDeviceSpec = std::variant<MouseSpec, TraceSpec, SyntheticSpec, OpenGazeSpec, PupilSpec>;

core::Result<GazeDeviceSpec> parseGazeDeviceSpec(std::string_view text);

// What a device needs from its surroundings.
struct GazeDeviceContext {
  foveation::DisplayGeometry display;  // renderPx is the window size
  Clock clock = steadyClock();
  CursorPositionCallback cursor;        // for mouse; from the window code
  SyntheticObserverSettings synthetic;  // seed and rate come from the spec/settings
};

core::Result<std::unique_ptr<GazeDevice>> openGazeDevice(const GazeDeviceSpec& spec,
                                                         const GazeDeviceContext& context);

}  // namespace fovea::gaze
