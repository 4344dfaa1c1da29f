#pragma once
// GazeDevice: the one interface the frame talks to. poll() never blocks:
// streaming devices run their I/O on a background thread and poll() only
// drains a bounded queue.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/gaze/gaze_sample.hpp"

namespace fovea::gaze {

struct GazeDeviceStats {
  std::uint64_t samples = 0;     // samples handed to poll()
  std::uint64_t received = 0;    // samples the device made (handed, dropped or waiting)
  std::uint64_t dropped = 0;     // oldest samples dropped because the queue was full
  std::uint64_t malformed = 0;   // input that could not be parsed (skipped, warned)
  std::uint64_t ignored = 0;     // well-formed input the device does not use (unknown records)
  std::uint64_t reconnects = 0;  // connections lost or given up on and tried again
  bool connected = true;         // devices without a connection are always connected
  // Memory a tracker's input can pin, both bounded: the most bytes held for
  // an unfinished record or message, and the sample queue's fixed length.
  std::size_t peakBufferedBytes = 0;
  std::size_t queueCapacity = 0;
};

class GazeDevice {
 public:
  virtual ~GazeDevice() = default;
  // Appends every sample that arrived since the last call, oldest first.
  virtual void poll(std::vector<GazeSample>& out) = 0;
  virtual GazeDeviceStats stats() const = 0;
  // "opengaze 127.0.0.1:4242", for logs and the HUD.
  virtual std::string describe() const = 0;
};

}  // namespace fovea::gaze
