#include "engine/core/result.hpp"

#include <gtest/gtest.h>

namespace fovea::core {
namespace {

Result<int> parsePositive(int value) {
  if (value <= 0) return fail("input: expected a positive number, found ", value);
  return value;
}

TEST(Result, CarriesValueOrMessage) {
  EXPECT_EQ(parsePositive(3).value(), 3);
  auto bad = parsePositive(-2);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "input: expected a positive number, found -2");
}

TEST(Result, PrefixedAddsContext) {
  auto bad = parsePositive(0);
  Result<int> wrapped = prefixed(bad.error(), "scene.json: ");
  EXPECT_EQ(wrapped.error().message, "scene.json: input: expected a positive number, found 0");
}

}  // namespace
}  // namespace fovea::core
