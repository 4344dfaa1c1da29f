#pragma once
// Gazepoint Open Gaze API client over TCP (default 127.0.0.1:4242). A
// background thread connects, enables the fixation point of gaze and the
// time, streams records, and reconnects with exponential backoff when the
// tracker disconnects or goes quiet.
#include <chrono>
#include <string>

#include "engine/gaze/streaming_device.hpp"

namespace fovea::gaze {

struct OpenGazeSettings {
  std::string host = "127.0.0.1";
  int port = 4242;
  glm::ivec2 screenPx{1280, 720};  // FPOG fractions are scaled by this (a full-screen window)
  std::chrono::milliseconds connectTimeout{1000};
  std::chrono::milliseconds stallTimeout{1000};  // no bytes for this long: reconnect
  // Between connection attempts: doubling from min to max. A tracker that
  // comes back must give gaze within 100 ms (issue 18): max plus a frame.
  std::chrono::milliseconds backoffMin{20};
  std::chrono::milliseconds backoffMax{50};
  std::chrono::milliseconds waitSlice{20};  // see StreamingGazeDevice
  // A REC with every field Open Gaze defines is under 300 bytes; a longer
  // line is counted as malformed as soon as it passes this, and its bytes
  // are dropped as they arrive, so a line of any length without a newline
  // never holds more than this in memory.
  std::size_t maxLineBytes = 4096;
  std::size_t queueCapacity = 1024;
  Clock clock = steadyClock();  // stamps samples, times the stall and the backoff
};

class OpenGazeDevice final : public StreamingGazeDevice {
 public:
  explicit OpenGazeDevice(OpenGazeSettings settings);
  ~OpenGazeDevice() override;
  std::string describe() const override;

 private:
  void run(std::stop_token stop) override;
  // Reads one connection until it closes, stalls or a stop is requested;
  // returns whether any point arrived (a healthy connection resets the backoff).
  bool stream(std::stop_token stop, class TcpSocket& socket);

  OpenGazeSettings settings_;
};

}  // namespace fovea::gaze
