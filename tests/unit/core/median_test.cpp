#include "engine/core/median.hpp"

#include <gtest/gtest.h>

namespace fovea::core {
namespace {

TEST(Median, OddEvenAndEmpty) {
  EXPECT_EQ(median({}), 0.0);
  EXPECT_EQ(median({7.0}), 7.0);
  EXPECT_EQ(median({9.0, 1.0, 5.0}), 5.0);             // unsorted input
  EXPECT_EQ(median({4.0, 1.0, 100.0, 2.0}), 3.0);      // mean of the middle two
  EXPECT_EQ(median({2.0, 2.0, 1e9, 2.0, -1e9}), 2.0);  // outliers do not move it
}

}  // namespace
}  // namespace fovea::core
