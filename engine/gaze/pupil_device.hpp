#pragma once
// Pupil Labs Core client (ZeroMQ). A background thread asks Pupil Remote
// (REQ, default port 50020) for "SUB_PORT", subscribes on that port to
// "surfaces.<name>" (gaze mapped onto a marker surface: the screen) or to
// "gaze." (gaze in the world camera image), and starts over from the
// request when the stream goes quiet, so a restarted Pupil Capture is found
// again even on a new port.
#include <chrono>
#include <cstdint>
#include <string>

#include "engine/gaze/streaming_device.hpp"

namespace zmq {
class socket_t;
}

namespace fovea::gaze {

struct PupilSettings {
  std::string host = "127.0.0.1";
  int port = 50020;
  std::string surface;  // empty: subscribe to "gaze."
  glm::ivec2 screenPx{1280, 720};
  double minConfidence = 0.6;  // below: the sample is invalid (Pupil's own default threshold)
  std::chrono::milliseconds requestTimeout{1000};
  std::chrono::milliseconds stallTimeout{1000};
  // Between attempts, doubling from min to max: as OpenGazeSettings.
  std::chrono::milliseconds backoffMin{20};
  std::chrono::milliseconds backoffMax{50};
  std::chrono::milliseconds waitSlice{20};  // see StreamingGazeDevice
  std::size_t queueCapacity = 1024;
  // ZeroMQ drops larger messages (and the connection) before they are held
  // whole: the most a hostile publisher can pin (payloads over 1 MiB are
  // then refused as malformed).
  std::int64_t maxMessageBytes = std::int64_t(16) << 20;
  Clock clock = steadyClock();  // stamps samples, times replies, the stall and the backoff
};

class PupilDevice final : public StreamingGazeDevice {
 public:
  explicit PupilDevice(PupilSettings settings);
  ~PupilDevice() override;
  std::string describe() const override;
  std::string topic() const;

 private:
  void run(std::stop_token stop) override;
  // Waits until the socket has a message, `timeout` passes on the clock or
  // a stop is requested, in waits of one slice.
  bool waitReadable(zmq::socket_t& socket, std::stop_token stop, std::chrono::milliseconds timeout);
  PupilSettings settings_;
};

}  // namespace fovea::gaze
