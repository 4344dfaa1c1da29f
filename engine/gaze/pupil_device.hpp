#pragma once
// Pupil Labs Core client (ZeroMQ). A background thread asks Pupil Remote
// (REQ, default port 50020) for "SUB_PORT", subscribes on that port to
// "surfaces.<name>" (gaze mapped onto a marker surface: the screen) or to
// "gaze." (gaze in the world camera image), and starts over from the
// request when the stream goes quiet, so a restarted Pupil Capture is found
// again even on a new port.
#include <chrono>
#include <string>

#include "engine/gaze/streaming_device.hpp"

namespace fovea::gaze {

struct PupilSettings {
  std::string host = "127.0.0.1";
  int port = 50020;
  std::string surface;  // empty: subscribe to "gaze."
  glm::ivec2 screenPx{1280, 720};
  double minConfidence = 0.6;  // below: the sample is invalid (Pupil's own default threshold)
  std::chrono::milliseconds requestTimeout{1000};
  std::chrono::milliseconds stallTimeout{1000};
  std::chrono::milliseconds backoffMin{50};
  std::chrono::milliseconds backoffMax{2000};
  std::size_t queueCapacity = 1024;
  Clock clock = steadyClock();
};

class PupilDevice final : public StreamingGazeDevice {
 public:
  explicit PupilDevice(PupilSettings settings);
  ~PupilDevice() override;
  std::string describe() const override;
  std::string topic() const;

 private:
  void run(std::stop_token stop) override;
  PupilSettings settings_;
};

}  // namespace fovea::gaze
