#include "engine/gaze/streaming_device.hpp"

#include <algorithm>

#include "engine/core/log.hpp"

namespace fovea::gaze {

StreamingGazeDevice::StreamingGazeDevice(std::size_t queueCapacity, Clock clock,
                                         std::chrono::milliseconds waitSlice)
    : queue_(queueCapacity), clock_(std::move(clock)), waitSlice_(waitSlice) {}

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
  stats.received = queue_.pushed();
  stats.malformed = malformed_.load(std::memory_order_relaxed);
  stats.ignored = ignored_.load(std::memory_order_relaxed);
  stats.reconnects = reconnects_.load(std::memory_order_relaxed);
  stats.connected = connected_.load(std::memory_order_relaxed);
  stats.peakBufferedBytes = peakBufferedBytes_.load(std::memory_order_relaxed);
  stats.queueCapacity = queue_.capacity();
  return stats;
}

void StreamingGazeDevice::countMalformed(const std::string& what) {
  const std::uint64_t count = malformed_.fetch_add(1, std::memory_order_relaxed) + 1;
  if (count <= 5 || count % 1000 == 0)
    core::logWarning(describe(), ": skipped malformed input (", count, " so far): ", what);
}

void StreamingGazeDevice::noteBufferedBytes(std::size_t bytes) {
  std::size_t peak = peakBufferedBytes_.load(std::memory_order_relaxed);
  while (bytes > peak && !peakBufferedBytes_.compare_exchange_weak(peak, bytes)) {
  }
}

bool StreamingGazeDevice::sleepFor(std::stop_token stop, std::chrono::duration<double> duration) {
  const double deadline = now() + duration.count();
  std::unique_lock lock(sleepMutex_);
  while (!stop.stop_requested()) {
    const double left = deadline - now();
    if (left <= 0.0) return true;
    beginWait();
    sleepWake_.wait_for(
        lock, stop,
        std::min<std::chrono::duration<double>>(std::chrono::duration<double>(left), waitSlice_),
        [] { return false; });
  }
  return false;
}

}  // namespace fovea::gaze
