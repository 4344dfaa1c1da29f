#pragma once
// The mouse as a gaze device: the default when no tracker is configured.
// The cursor comes from a callback that the window code (engine/gpu/window*,
// the only place GLFW may be used) supplies, so this file needs no GLFW.
#include <functional>
#include <optional>

#include <glm/vec2.hpp>

#include "engine/gaze/gaze_device.hpp"

namespace fovea::gaze {

// Cursor position in window pixels (top-left origin), nullopt when the
// cursor is outside the window or the window has no focus.
using CursorPositionCallback = std::function<std::optional<glm::dvec2>()>;

class MouseGazeDevice final : public GazeDevice {
 public:
  MouseGazeDevice(CursorPositionCallback cursor, Clock clock = steadyClock());
  // One sample per poll: the cursor now.
  void poll(std::vector<GazeSample>& out) override;
  GazeDeviceStats stats() const override;
  std::string describe() const override { return "mouse"; }

 private:
  CursorPositionCallback cursor_;
  Clock clock_;
  std::uint64_t samples_ = 0;
};

}  // namespace fovea::gaze
