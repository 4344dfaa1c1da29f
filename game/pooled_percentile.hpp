#pragma once
// The nearest-rank percentile of many values pooled together (every pixel of
// every frame of a run), exactly, in memory for only the values above it.
// With the total count n known in advance, the q-th percentile is the
// smallest value with at least q·n values ≤ it: the value at ascending rank
// r = ⌈q·n⌉ − 1, i.e. the smallest of the n − r largest values. A min-heap
// of those n − r (1 % of n for q = 0.99) is all that is kept, so a long run
// at 1280×720 holds megabytes, not the gigabytes of all its maps.
#include <cstddef>
#include <functional>
#include <queue>
#include <span>
#include <vector>

namespace fovea::game {

class PooledPercentile {
 public:
  // q in (0, 1]; totalCount ≥ 1 values will be added.
  PooledPercentile(std::size_t totalCount, double q);
  void add(std::span<const float> values);
  std::size_t added() const { return added_; }
  // Only once all totalCount values are in (asserted); values must not be NaN.
  float value() const;

 private:
  std::size_t total_;
  std::size_t keep_;  // n − r
  std::size_t added_ = 0;
  std::priority_queue<float, std::vector<float>, std::greater<float>> largest_;
};

}  // namespace fovea::game
