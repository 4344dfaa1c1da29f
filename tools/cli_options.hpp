#pragma once
// Typed options of `fovea`'s subcommands: CLI11 hands over the text, a
// reader of tools/option_text.hpp turns it into the value, and its error
// reaches the user as `--name: expected …, found "…"`. CLI11's own
// conversions are not used for numbers: they read "010" as octal 8 and put
// no "found" in their errors.
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "tools/option_text.hpp"

namespace fovea::cli {

namespace detail {
template <typename T>
struct Unwrapped {
  using type = T;
};
template <typename T>
struct Unwrapped<std::optional<T>> {
  using type = T;
};
}  // namespace detail

// A value as --help shows it as a default (an optional shows none).
template <typename T>
std::string defaultText(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}
inline std::string defaultText(const glm::ivec2& size) {
  return std::to_string(size.x) + "x" + std::to_string(size.y);
}
template <typename T>
std::string defaultText(const std::optional<T>&) {
  return {};  // an optional target has no default: absent means "not given"
}
template <typename T>
std::string defaultText(const std::vector<T>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ",") + defaultText(item);
  return text;
}

// Adds option `name` (e.g. "--res") whose text `read` (text ->
// core::Result<V>) turns into `target`, a V-compatible value or optional.
// The later of repeated options wins (tools/main.cpp sets that policy).
template <typename Target, typename Read>
CLI::Option* addRead(CLI::App& app, const std::string& name, Target& target, Read read,
                     const std::string& description, const std::string& typeName) {
  using Value = typename detail::Unwrapped<Target>::type;
  const std::string shown = defaultText(target);
  CLI::Option* option = app.add_option(
      name,
      [&target, read, name](const CLI::results_t& texts) {
        auto value = read(texts.back());
        if (!value) throw CLI::ValidationError(name, value.error().message);
        target = static_cast<Value>(*value);
        return true;
      },
      description);
  option->type_name(typeName);
  if (!shown.empty()) option->default_str(shown);
  return option;
}

// A whole number from `min` to `max` into an int, a 64-bit seed or an optional.
template <typename Target>
CLI::Option* addWholeNumber(CLI::App& app, const std::string& name, Target& target, long long min,
                            long long max, const std::string& description,
                            const std::string& typeName = "N") {
  return addRead(
      app, name, target, [min, max](std::string_view t) { return parseWholeNumber(t, min, max); },
      description, typeName);
}

// A number in [min, max] into a double, a float or an optional.
template <typename Target>
CLI::Option* addNumber(CLI::App& app, const std::string& name, Target& target, double min,
                       double max, const std::string& description,
                       const std::string& typeName = "X") {
  return addRead(
      app, name, target, [min, max](std::string_view t) { return parseNumber(t, min, max); },
      description, typeName);
}

// A number in (0, max] into a double, a float or an optional.
template <typename Target>
CLI::Option* addPositiveNumber(CLI::App& app, const std::string& name, Target& target, double max,
                               const std::string& description, const std::string& typeName = "X") {
  return addRead(
      app, name, target, [max](std::string_view t) { return parsePositiveNumber(t, max); },
      description, typeName);
}

// "WxH" into a glm::ivec2 or an optional one.
template <typename Target>
CLI::Option* addSize(CLI::App& app, const std::string& name, Target& target,
                     const std::string& description) {
  return addRead(app, name, target, parseSize, description, "WxH");
}

// One of `choices` into a std::string; --help lists them as its type.
inline CLI::Option* addChoice(CLI::App& app, const std::string& name, std::string& target,
                              const std::vector<std::string>& choices,
                              const std::string& description) {
  std::string typeName;
  for (const auto& choice : choices) typeName += (typeName.empty() ? "" : "|") + choice;
  return addRead(
      app, name, target, [choices](std::string_view t) { return parseChoice(t, choices); },
      description, typeName);
}

}  // namespace fovea::cli
