#pragma once
// The median of timings: robust to the outliers a shared machine throws in
// (the bench's per-pass times, the tour's per-frame AO times).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace fovea::core {

// 0 for no values; the mean of the middle two for an even count.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

}  // namespace fovea::core
