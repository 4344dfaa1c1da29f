#pragma once
// One gaze measurement as every device delivers it.
#include <cstdint>
#include <functional>

#include <glm/vec2.hpp>

namespace fovea::gaze {

enum class GazeSource : std::uint8_t { mouse, trace, synthetic, opengaze, pupil };
const char* gazeSourceName(GazeSource source);

struct GazeSample {
  double timeSec = 0.0;     // core::steadySeconds() time base (trackers are mapped onto it)
  glm::dvec2 positionPx{};  // window pixels, origin top-left, +y down; meaningless when !valid
  bool valid = false;       // false during blinks and tracking loss
  float confidence = 0.0f;  // 0..1 where the device reports one, else 1 for valid samples
  GazeSource source = GazeSource::mouse;
  bool operator==(const GazeSample&) const = default;
};

// The clock a device stamps samples with; tests and the bench pass virtual clocks.
using Clock = std::function<double()>;
Clock steadyClock();

}  // namespace fovea::gaze
