#include "game/pooled_percentile.hpp"

#include <cassert>
#include <cmath>

namespace fovea::game {

PooledPercentile::PooledPercentile(std::size_t totalCount, double q) : total_(totalCount) {
  assert(totalCount >= 1 && q > 0.0 && q <= 1.0);
  // The same rank as reference::summarizeJnd's per-image p99.
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(totalCount))) - 1;
  keep_ = totalCount - rank;
}

void PooledPercentile::add(std::span<const float> values) {
  for (float v : values) {
    if (largest_.size() < keep_) {
      largest_.push(v);
    } else if (v > largest_.top()) {
      largest_.pop();
      largest_.push(v);
    }
  }
  added_ += values.size();
}

float PooledPercentile::value() const {
  assert(added_ == total_ && !largest_.empty());
  return largest_.top();
}

}  // namespace fovea::game
