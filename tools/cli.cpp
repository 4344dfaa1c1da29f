#include "tools/cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fovea::cli {
namespace {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> table;
  return table;
}

}  // namespace

Registration::Registration(std::string name, std::string summary, CommandFunction run,
                           std::vector<std::string> flagNames) {
  registry()[name] = Command{name, std::move(summary), run, std::move(flagNames)};
}

const std::map<std::string, Command>& commands() { return registry(); }

core::Result<Args> Args::parse(const std::string& command, const std::vector<std::string>& argv,
                               const std::vector<std::string>& flagNames) {
  Args args;
  args.command_ = command;
  args.commandLine_ = "fovea " + command;
  for (const auto& arg : argv)
    args.commandLine_ +=
        arg.find_first_of(" \t'\"") == std::string::npos ? " " + arg : " '" + arg + "'";
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      args.positional_.push_back(arg);
      continue;
    }
    std::string key = arg.substr(2);
    std::string value;
    if (auto eq = key.find('='); eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else if (std::find(flagNames.begin(), flagNames.end(), key) != flagNames.end()) {
      value = "1";
    } else if (i + 1 < argv.size()) {
      value = argv[++i];
    } else {
      return core::fail("option --", key, " expects a value");
    }
    args.values_[key] = value;
  }
  return args;
}

std::optional<std::string> Args::value(const std::string& key) const {
  used_[key] = true;
  auto it = values_.find(key);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::valueOr(const std::string& key, const std::string& fallback) const {
  return value(key).value_or(fallback);
}

bool Args::flag(const std::string& key) const { return value(key).has_value(); }

core::Result<void> Args::checkAllUsed() const {
  std::string unknown;
  for (const auto& [key, value] : values_)
    if (!used_.count(key)) unknown += (unknown.empty() ? "--" : ", --") + key;
  if (!unknown.empty())
    return core::fail("unknown option ", unknown, " (see `fovea help` for the accepted options)");
  return {};
}

core::Result<glm::dvec2> parsePoint(const std::string& text, const std::string& what,
                                    const std::string& meaning) {
  std::istringstream in(text);
  glm::dvec2 point;
  char comma = 0;
  if (!(in >> point.x >> comma >> point.y) || comma != ',' || !in.eof() ||
      !std::isfinite(point.x) || !std::isfinite(point.y))
    return core::fail(what, ": expected X,Y ", meaning, ", found \"", text, "\"");
  return point;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

core::Result<std::pair<int, int>> parseSize(const std::string& text, const std::string& what) {
  int width = 0, height = 0;
  char separator = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &separator, &height, &extra) != 3 ||
      separator != 'x' || width <= 0 || height <= 0)
    return core::fail(what,
                      ": expected WIDTHxHEIGHT with positive integers, e.g. 1280x720, found \"",
                      text, "\"");
  return std::pair{width, height};
}

int reportError(const std::string& command, const core::Error& error) {
  std::fprintf(stderr, "fovea %s: %s\n", command.c_str(), error.message.c_str());
  return 1;
}

}  // namespace fovea::cli
