#include "game/pooled_percentile.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

using fovea::game::PooledPercentile;

namespace {

// The nearest rank the JND summary uses: the smallest value with at least q·n values ≤ it.
float sortedNearestRank(std::vector<float> values, double q) {
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size()))) - 1;
  return values[rank];
}

}  // namespace

TEST(PooledPercentile, EqualsTheNearestRankOfAllValuesSortedTogether) {
  std::mt19937 random(7);
  std::exponential_distribution<float> jnd(3.0f);
  for (std::size_t n : {1u, 2u, 99u, 100u, 101u, 1000u, 23456u}) {
    std::vector<float> all(n);
    for (float& v : all) v = jnd(random);
    PooledPercentile pooled(n, 0.99);
    // Added in uneven chunks, as frames of different content would be.
    for (std::size_t begin = 0; begin < n;) {
      const std::size_t size = std::min<std::size_t>(n - begin, 1 + begin % 377);
      pooled.add(std::span<const float>(all).subspan(begin, size));
      begin += size;
    }
    EXPECT_EQ(pooled.added(), n);
    EXPECT_EQ(pooled.value(), sortedNearestRank(all, 0.99)) << n << " values";
  }
}

TEST(PooledPercentile, ZerosAndTiesAndTheMaximum) {
  // 990 zeros and 10 ones: the 99th percentile is the 990th value, 0; one
  // more 1 among the first 990 makes it 1.
  std::vector<float> values(1000, 0.0f);
  std::fill(values.end() - 10, values.end(), 1.0f);
  PooledPercentile zeros(values.size(), 0.99);
  zeros.add(values);
  EXPECT_EQ(zeros.value(), 0.0f);
  values[0] = 1.0f;
  PooledPercentile ones(values.size(), 0.99);
  ones.add(values);
  EXPECT_EQ(ones.value(), 1.0f);
  PooledPercentile max(values.size(), 1.0);
  values[500] = 5.0f;
  max.add(values);
  EXPECT_EQ(max.value(), 5.0f);
}
