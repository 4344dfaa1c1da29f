#pragma once
// Replaying a recorded trace as a device, and recording any device to a trace.
#include <filesystem>
#include <memory>

#include "engine/gaze/gaze_device.hpp"
#include "engine/gaze/trace_file.hpp"

namespace fovea::gaze {

// Hands out each trace sample once the clock has passed startSec + its time.
// With a virtual clock and startSec = 0 the samples come back bit for bit.
class TraceReplayDevice final : public GazeDevice {
 public:
  TraceReplayDevice(GazeTrace trace, std::string name, Clock clock = steadyClock());
  TraceReplayDevice(GazeTrace trace, std::string name, Clock clock, double startSec);
  void poll(std::vector<GazeSample>& out) override;
  GazeDeviceStats stats() const override;
  std::string describe() const override { return "trace " + name_; }
  bool finished() const { return next_ == trace_.samples.size(); }
  const GazeTrace& trace() const { return trace_; }

 private:
  GazeTrace trace_;
  std::string name_;
  Clock clock_;
  double startSec_;
  std::size_t next_ = 0;
};

// Wraps a device: poll() passes the samples through and keeps a copy, with
// times relative to startSec. Times that go backwards are clamped to the
// previous one so that the file always reads back.
class TraceRecorder final : public GazeDevice {
 public:
  TraceRecorder(std::unique_ptr<GazeDevice> device, foveation::DisplayGeometry display,
                double startSec);
  void poll(std::vector<GazeSample>& out) override;
  GazeDeviceStats stats() const override { return device_->stats(); }
  std::string describe() const override { return device_->describe() + " (recording)"; }
  const GazeTrace& trace() const { return trace_; }
  core::Result<void> save(const std::filesystem::path& path) const;

 private:
  std::unique_ptr<GazeDevice> device_;
  GazeTrace trace_;
  double startSec_;
};

}  // namespace fovea::gaze
