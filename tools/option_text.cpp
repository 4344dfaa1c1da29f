#include "tools/option_text.hpp"

#include <charconv>
#include <cmath>

namespace fovea::cli {
namespace {

// `text` wholly read as a T by std::from_chars (decimal, no sign '+', no spaces).
template <typename T>
bool readWhole(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  return !text.empty() && error == std::errc() && stop == end;
}

template <typename T>
bool readFinite(std::string_view text, T& value) {
  return readWhole(text, value) && std::isfinite(value);
}

// Every field between commas, empty ones included ("1,,2" has three), without
// the blanks around it: a quoted "900, 300" reads as "900,300".
std::vector<std::string_view> commaFields(std::string_view text) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t comma = text.find(',', start);
    std::string_view field =
        text.substr(start, comma == std::string_view::npos ? comma : comma - start);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    fields.push_back(field);
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

core::Result<long long> parseWholeNumber(std::string_view text, long long min, long long max) {
  long long value = 0;
  if (readWhole(text, value) && value >= min && value <= max) return value;
  if (max == std::numeric_limits<long long>::max())
    return core::fail("expected a whole number >= ", min, ", found \"", text, "\"");
  return core::fail("expected a whole number from ", min, " to ", max, ", found \"", text, "\"");
}

core::Result<double> parseNumber(std::string_view text, double min, double max) {
  double value = 0.0;
  if (readFinite(text, value) && value >= min && value <= max) return value;
  const bool low = std::isfinite(min), high = std::isfinite(max);
  if (low && high)
    return core::fail("expected a number from ", min, " to ", max, ", found \"", text, "\"");
  if (low) return core::fail("expected a number >= ", min, ", found \"", text, "\"");
  if (high) return core::fail("expected a number <= ", max, ", found \"", text, "\"");
  return core::fail("expected a number, found \"", text, "\"");
}

core::Result<double> parsePositiveNumber(std::string_view text, double max) {
  double value = 0.0;
  if (readFinite(text, value) && value > 0.0 && value <= max) return value;
  if (std::isfinite(max))
    return core::fail("expected a number in (0, ", max, "], found \"", text, "\"");
  return core::fail("expected a positive number, found \"", text, "\"");
}

core::Result<glm::ivec2> parseSize(std::string_view text) {
  const std::size_t x = text.find('x');
  glm::ivec2 size{0};
  if (x == std::string_view::npos || !readWhole(text.substr(0, x), size.x) ||
      !readWhole(text.substr(x + 1), size.y) || size.x <= 0 || size.y <= 0)
    return core::fail("expected WIDTHxHEIGHT with positive integers, e.g. 1280x720, found \"", text,
                      "\"");
  return size;
}

core::Result<glm::dvec2> parsePoint(std::string_view text, std::string_view meaning) {
  const auto fields = commaFields(text);
  glm::dvec2 point{0.0};
  if (fields.size() != 2 || !readFinite(fields[0], point.x) || !readFinite(fields[1], point.y))
    return core::fail("expected X,Y ", meaning, ", found \"", text, "\"");
  return point;
}

core::Result<glm::vec3> parseVec3(std::string_view text) {
  const auto fields = commaFields(text);
  glm::vec3 v{0.0f};
  if (fields.size() != 3 || !readFinite(fields[0], v.x) || !readFinite(fields[1], v.y) ||
      !readFinite(fields[2], v.z))
    return core::fail("expected X,Y,Z (three numbers), found \"", text, "\"");
  return v;
}

core::Result<std::string> parseChoice(std::string_view text,
                                      const std::vector<std::string>& choices) {
  std::string expected;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i] == text) return choices[i];
    expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  }
  return core::fail("expected ", expected, ", found \"", text, "\"");
}

std::vector<std::string> splitList(std::string_view text) {
  std::vector<std::string> items;
  for (const auto field : commaFields(text))
    if (!field.empty()) items.emplace_back(field);
  return items;
}

}  // namespace fovea::cli
