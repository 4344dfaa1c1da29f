#include "tools/assets/number_options.hpp"

#include <charconv>
#include <cmath>

namespace fovea::assets {

core::Result<std::uint64_t> parseCount(const std::string& text, const std::string& what) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size())
    return core::fail(what, ": expected a non-negative integer, found \"", text, "\"");
  return value;
}

core::Result<double> parsePositive(const std::string& text, const std::string& what) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc() || end != text.data() + text.size() ||
      !std::isfinite(value) || value <= 0.0)
    return core::fail(what, ": expected a positive number, found \"", text, "\"");
  return value;
}

}  // namespace fovea::assets
