#include "engine/gaze/sample_queue.hpp"

#include <cassert>

namespace fovea::gaze {

SampleQueue::SampleQueue(std::size_t capacity) : ring_(capacity) { assert(capacity > 0); }

void SampleQueue::push(const GazeSample& sample) {
  std::lock_guard lock(mutex_);
  ++pushed_;
  if (size_ == ring_.size()) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
    ++dropped_;
  }
  ring_[(head_ + size_) % ring_.size()] = sample;
  ++size_;
}

void SampleQueue::drainInto(std::vector<GazeSample>& out) {
  std::lock_guard lock(mutex_);
  for (std::size_t i = 0; i < size_; ++i) out.push_back(ring_[(head_ + i) % ring_.size()]);
  delivered_ += size_;
  head_ = 0;
  size_ = 0;
}

std::uint64_t SampleQueue::dropped() const {
  std::lock_guard lock(mutex_);
  return dropped_;
}

std::uint64_t SampleQueue::delivered() const {
  std::lock_guard lock(mutex_);
  return delivered_;
}

std::uint64_t SampleQueue::pushed() const {
  std::lock_guard lock(mutex_);
  return pushed_;
}

}  // namespace fovea::gaze
