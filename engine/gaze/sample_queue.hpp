#pragma once
// A bounded hand-over between a device thread and the frame: a fixed ring,
// so a stalled frame loop costs a bounded amount of memory; when it is full
// the oldest sample is dropped (the newest gaze matters most) and counted.
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "engine/gaze/gaze_sample.hpp"

namespace fovea::gaze {

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t capacity = 1024);
  void push(const GazeSample& sample);
  // Moves everything queued to the end of `out`, oldest first.
  void drainInto(std::vector<GazeSample>& out);
  std::uint64_t dropped() const;
  std::uint64_t delivered() const;
  std::uint64_t pushed() const;  // every push: delivered + dropped + still queued
  std::size_t capacity() const { return ring_.size(); }

 private:
  mutable std::mutex mutex_;
  std::vector<GazeSample> ring_;
  std::size_t head_ = 0;  // index of the oldest sample
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t delivered_ = 0;
  std::uint64_t pushed_ = 0;
};

}  // namespace fovea::gaze
