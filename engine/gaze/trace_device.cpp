#include "engine/gaze/trace_device.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::gaze {

TraceReplayDevice::TraceReplayDevice(GazeTrace trace, std::string name, Clock clock)
    : trace_(std::move(trace)), name_(std::move(name)), clock_(std::move(clock)) {
  startSec_ = clock_();
}

TraceReplayDevice::TraceReplayDevice(GazeTrace trace, std::string name, Clock clock,
                                     double startSec)
    : trace_(std::move(trace)),
      name_(std::move(name)),
      clock_(std::move(clock)),
      startSec_(startSec) {}

void TraceReplayDevice::poll(std::vector<GazeSample>& out) {
  const double elapsed = clock_() - startSec_;
  while (next_ < trace_.samples.size() && trace_.samples[next_].timeSec <= elapsed) {
    const TraceSample& recorded = trace_.samples[next_++];
    GazeSample sample;
    sample.timeSec = startSec_ + recorded.timeSec;
    sample.positionPx = recorded.positionPx;
    sample.valid = recorded.valid;
    sample.confidence = recorded.valid ? 1.0f : 0.0f;
    sample.source = GazeSource::trace;
    out.push_back(sample);
  }
}

GazeDeviceStats TraceReplayDevice::stats() const {
  GazeDeviceStats stats;
  stats.samples = next_;
  stats.received = next_;
  return stats;
}

TraceRecorder::TraceRecorder(std::unique_ptr<GazeDevice> device, foveation::DisplayGeometry display,
                             double startSec)
    : device_(std::move(device)), trace_{display, {}}, startSec_(startSec) {}

void TraceRecorder::poll(std::vector<GazeSample>& out) {
  const std::size_t first = out.size();
  device_->poll(out);
  for (std::size_t i = first; i < out.size(); ++i) {
    const GazeSample& sample = out[i];
    double time = std::max(0.0, sample.timeSec - startSec_);
    if (!trace_.samples.empty()) time = std::max(time, trace_.samples.back().timeSec);
    // A valid sample must have a finite position to read back (parseTrace checks).
    const bool valid =
        sample.valid && std::isfinite(sample.positionPx.x) && std::isfinite(sample.positionPx.y);
    trace_.samples.push_back({time, sample.positionPx, valid});
  }
}

core::Result<void> TraceRecorder::save(const std::filesystem::path& path) const {
  return writeTraceFile(path, trace_);
}

}  // namespace fovea::gaze
