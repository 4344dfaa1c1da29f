// The readers behind every typed option of `fovea`: the whole text must be
// the value, and an error says what was expected and quotes what was found.
#include "tools/option_text.hpp"

#include <gtest/gtest.h>

namespace fovea::cli {
namespace {

template <typename T>
std::string errorOf(const core::Result<T>& result) {
  return result ? "no error" : result.error().message;
}

TEST(OptionText, WholeNumbersAreDecimalAndInRange) {
  EXPECT_EQ(parseWholeNumber("010", 0, 100).value(), 10);  // not octal
  EXPECT_EQ(parseWholeNumber("-3", -5, 5).value(), -3);
  EXPECT_EQ(errorOf(parseWholeNumber("2.5", 1, 64)),
            "expected a whole number from 1 to 64, found \"2.5\"");
  EXPECT_EQ(errorOf(parseWholeNumber("65", 1, 64)),
            "expected a whole number from 1 to 64, found \"65\"");
  EXPECT_EQ(errorOf(parseWholeNumber("", 0)), "expected a whole number >= 0, found \"\"");
  EXPECT_EQ(errorOf(parseWholeNumber("7x", 0)), "expected a whole number >= 0, found \"7x\"");
}

TEST(OptionText, NumbersAreFiniteAndInRange) {
  EXPECT_DOUBLE_EQ(parseNumber("1e3").value(), 1000.0);
  EXPECT_EQ(errorOf(parseNumber("inf")), "expected a number, found \"inf\"");
  EXPECT_EQ(errorOf(parseNumber("0.5", 1.0, 2000.0)),
            "expected a number from 1 to 2000, found \"0.5\"");
  EXPECT_DOUBLE_EQ(parsePositiveNumber("179", 179.0).value(), 179.0);
  EXPECT_EQ(errorOf(parsePositiveNumber("0")), "expected a positive number, found \"0\"");
  EXPECT_EQ(errorOf(parsePositiveNumber("200", 179.0)),
            "expected a number in (0, 179], found \"200\"");
  EXPECT_EQ(errorOf(parsePositiveNumber("nan", 179.0)),
            "expected a number in (0, 179], found \"nan\"");
}

TEST(OptionText, SizesPointsAndVectors) {
  EXPECT_EQ(parseSize("1280x720").value(), glm::ivec2(1280, 720));
  for (const char* bad : {"0x5", "12x", "x5", "12x5x3", "12 x5", "-4x5"})
    EXPECT_EQ(errorOf(parseSize(bad)),
              std::string("expected WIDTHxHEIGHT with positive integers, e.g. 1280x720, found \"") +
                  bad + "\"")
        << bad;
  EXPECT_EQ(parsePoint("900, 300", "in pixels").value(), glm::dvec2(900.0, 300.0));
  EXPECT_EQ(errorOf(parsePoint("1,", "in pixels")), "expected X,Y in pixels, found \"1,\"");
  EXPECT_EQ(errorOf(parsePoint("1,2,3", "in pixels")), "expected X,Y in pixels, found \"1,2,3\"");
  EXPECT_EQ(parseVec3("0,1.5,-2").value(), glm::vec3(0.0f, 1.5f, -2.0f));
  EXPECT_EQ(errorOf(parseVec3("1,2")), "expected X,Y,Z (three numbers), found \"1,2\"");
}

TEST(OptionText, ChoicesAndLists) {
  EXPECT_EQ(parseChoice("z", {"y", "z"}).value(), "z");
  EXPECT_EQ(errorOf(parseChoice("x", {"y", "z"})), "expected y or z, found \"x\"");
  EXPECT_EQ(errorOf(parseChoice("x", {"off", "full", "gaze"})),
            "expected off, full or gaze, found \"x\"");
  EXPECT_EQ(errorOf(parseChoice("x", {"opengaze"})), "expected opengaze, found \"x\"");
  EXPECT_EQ(splitList("a,b,,c"), (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_TRUE(splitList("").empty());
}

}  // namespace
}  // namespace fovea::cli
