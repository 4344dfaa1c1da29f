#pragma once
// Base of the devices that read a stream (network trackers): run() loops on
// a background thread and publish()es samples into a SampleQueue; poll()
// on the frame's thread only drains the queue, so it never waits on I/O.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <stop_token>
#include <string>
#include <thread>

#include "engine/gaze/gaze_device.hpp"
#include "engine/gaze/sample_queue.hpp"

namespace fovea::gaze {

class StreamingGazeDevice : public GazeDevice {
 public:
  void poll(std::vector<GazeSample>& out) final { queue_.drainInto(out); }
  GazeDeviceStats stats() const override;

 protected:
  explicit StreamingGazeDevice(std::size_t queueCapacity);
  // Derived constructors call start() last and derived destructors call
  // stop() first: run() uses the derived object's members.
  void start();
  void stop();
  virtual void run(std::stop_token stop) = 0;

  void publish(const GazeSample& sample) { queue_.push(sample); }
  // Counts one piece of bad input and logs the first few and then every
  // thousandth, so a tracker sending nonsense cannot flood the log.
  void countMalformed(const std::string& what);
  void countIgnored() { ignored_.fetch_add(1, std::memory_order_relaxed); }
  void countReconnect() { reconnects_.fetch_add(1, std::memory_order_relaxed); }
  void setConnected(bool connected) { connected_.store(connected, std::memory_order_relaxed); }
  // Sleeps up to `duration`; returns early (false) once a stop is requested.
  bool sleepFor(std::stop_token stop, std::chrono::duration<double> duration);

 private:
  SampleQueue queue_;
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> ignored_{0};
  std::atomic<std::uint64_t> reconnects_{0};
  std::atomic<bool> connected_{false};
  std::mutex sleepMutex_;
  std::condition_variable_any sleepWake_;
  std::jthread thread_;
};

}  // namespace fovea::gaze
