#include "engine/gaze/mouse_device.hpp"

#include <cassert>
#include <cmath>

namespace fovea::gaze {

MouseGazeDevice::MouseGazeDevice(CursorPositionCallback cursor, Clock clock)
    : cursor_(std::move(cursor)), clock_(std::move(clock)) {
  assert(cursor_ && clock_);
}

void MouseGazeDevice::poll(std::vector<GazeSample>& out) {
  GazeSample sample;
  sample.timeSec = clock_();
  sample.source = GazeSource::mouse;
  if (const auto cursor = cursor_();
      cursor && std::isfinite(cursor->x) && std::isfinite(cursor->y)) {
    sample.positionPx = *cursor;
    sample.valid = true;
    sample.confidence = 1.0f;
  }
  out.push_back(sample);
  ++samples_;
}

GazeDeviceStats MouseGazeDevice::stats() const {
  GazeDeviceStats stats;
  stats.samples = samples_;
  stats.received = samples_;
  return stats;
}

}  // namespace fovea::gaze
