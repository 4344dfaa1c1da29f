#pragma once
// Reading the values of `fovea`'s options strictly: the whole text must be
// the value. An error says what was expected and quotes what was found; the
// option's name goes in front of it (tools/cli_options.hpp puts it there),
// as in `--res: expected WIDTHxHEIGHT …, found "0x5"`. No CLI11 here, so
// the helpers that read scenes and gazes use these too.
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::cli {

// A whole number from `min` to `max` (written ">= min" when max is the
// largest long long), in decimal.
core::Result<long long> parseWholeNumber(std::string_view text, long long min,
                                         long long max = std::numeric_limits<long long>::max());

// A finite number from `min` to `max` ("a number" when unbounded).
core::Result<double> parseNumber(std::string_view text,
                                 double min = -std::numeric_limits<double>::infinity(),
                                 double max = std::numeric_limits<double>::infinity());

// A number in (0, max] ("a positive number" when unbounded).
core::Result<double> parsePositiveNumber(std::string_view text,
                                         double max = std::numeric_limits<double>::infinity());

// "WxH" such as "1280x720", both positive.
core::Result<glm::ivec2> parseSize(std::string_view text);

// "X,Y": two finite numbers; `meaning` says what they are, e.g. "in render
// pixels (origin top-left)".
core::Result<glm::dvec2> parsePoint(std::string_view text, std::string_view meaning);

// "X,Y,Z": three finite numbers.
core::Result<glm::vec3> parseVec3(std::string_view text);

// One of `choices`: "expected y or z, found \"x\"".
core::Result<std::string> parseChoice(std::string_view text,
                                      const std::vector<std::string>& choices);

// "a,b,,c" as {"a", "b", "c"}: option values that list several items.
std::vector<std::string> splitList(std::string_view text);

}  // namespace fovea::cli
