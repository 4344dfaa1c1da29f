#include "engine/gaze/streaming_device.hpp"

#include "engine/core/log.hpp"

namespace fovea::gaze {

StreamingGazeDevice::StreamingGazeDevice(std::size_t queueCapacity) : queue_(queueCapacity) {}

void StreamingGazeDevice::start() {
  thread_ = std::jthread([this](std::stop_token stop) { run(stop); });
}

void StreamingGazeDevice::stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  sleepWake_.notify_all();
  thread_.join();
}

GazeDeviceStats StreamingGazeDevice::stats() const {
  GazeDeviceStats stats;
  stats.samples = queue_.delivered();
  stats.dropped = queue_.dropped();
  stats.malformed = malformed_.load(std::memory_order_relaxed);
  stats.ignored = ignored_.load(std::memory_order_relaxed);
  stats.reconnects = reconnects_.load(std::memory_order_relaxed);
  stats.connected = connected_.load(std::memory_order_relaxed);
  return stats;
}

void StreamingGazeDevice::countMalformed(const std::string& what) {
  const std::uint64_t count = malformed_.fetch_add(1, std::memory_order_relaxed) + 1;
  if (count <= 5 || count % 1000 == 0)
    core::logWarning(describe(), ": skipped malformed input (", count, " so far): ", what);
}

bool StreamingGazeDevice::sleepFor(std::stop_token stop, std::chrono::duration<double> duration) {
  std::unique_lock lock(sleepMutex_);
  sleepWake_.wait_for(lock, stop, duration, [] { return false; });
  return !stop.stop_requested();
}

}  // namespace fovea::gaze
