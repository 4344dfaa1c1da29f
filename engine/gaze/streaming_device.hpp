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
  // How many times the thread has begun to wait (for input, a reply, a
  // backoff slice). Every wait is at most one wait slice of real time, and
  // the thread reads its clock after each, so a test that moves an injected
  // clock and then sees this grow by 2 knows the thread has acted on the new
  // time and on what had arrived, and is idle again.
  std::uint64_t waitsBegun() const { return waits_.load(std::memory_order_acquire); }

 protected:
  // `clock` times the stall and backoff deadlines and stamps samples;
  // `waitSlice` is the longest real time a wait lasts before the thread
  // looks at its clock and for a stop request again.
  StreamingGazeDevice(std::size_t queueCapacity, Clock clock, std::chrono::milliseconds waitSlice);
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
  // The input held for an unfinished record or message, for the peak in stats().
  void noteBufferedBytes(std::size_t bytes);
  double now() const { return clock_(); }
  std::chrono::milliseconds waitSlice() const { return waitSlice_; }
  // Called as the thread begins each wait of at most waitSlice().
  void beginWait() { waits_.fetch_add(1, std::memory_order_release); }
  // Sleeps until `duration` has passed on the clock, in waits of at most a
  // slice; returns early (false) once a stop is requested.
  bool sleepFor(std::stop_token stop, std::chrono::duration<double> duration);

 private:
  SampleQueue queue_;
  std::atomic<std::uint64_t> malformed_{0};
  std::atomic<std::uint64_t> ignored_{0};
  std::atomic<std::uint64_t> reconnects_{0};
  std::atomic<bool> connected_{false};
  std::atomic<std::size_t> peakBufferedBytes_{0};
  std::atomic<std::uint64_t> waits_{0};
  Clock clock_;
  std::chrono::milliseconds waitSlice_;
  std::mutex sleepMutex_;
  std::condition_variable_any sleepWake_;
  std::jthread thread_;
};

}  // namespace fovea::gaze
