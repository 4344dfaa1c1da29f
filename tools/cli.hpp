#pragma once
// The `fovea` CLI: a table of subcommands and a small argument parser.
// A subcommand file registers itself with
//   static const fovea::cli::Registration reg{"name", "one-line summary", run};
// where run(const Args&) returns the process exit code.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"

namespace fovea::cli {

// Parsed `--key value`, `--key=value`, `--flag` and positional arguments.
// Every option a command reads is marked used; leftovers are reported as
// unknown so a typo never passes silently.
class Args {
 public:
  static core::Result<Args> parse(const std::string& command, const std::vector<std::string>& argv,
                                  const std::vector<std::string>& flagNames);
  std::optional<std::string> value(const std::string& key) const;
  std::string valueOr(const std::string& key, const std::string& fallback) const;
  bool flag(const std::string& key) const;
  const std::vector<std::string>& positional() const { return positional_; }
  // Call after reading every option: an error naming each option not read.
  core::Result<void> checkAllUsed() const;
  const std::string& command() const { return command_; }
  // "fovea COMMAND ARGS…" as typed (arguments with spaces quoted), for
  // reports that must say how to reproduce them.
  const std::string& commandLine() const { return commandLine_; }

 private:
  std::string command_;
  std::string commandLine_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
  mutable std::map<std::string, bool> used_;
};

// Parses "X,Y" (two finite numbers); `meaning` says what they are, for the error.
core::Result<glm::dvec2> parsePoint(const std::string& text, const std::string& what,
                                    const std::string& meaning);

// "a,b,,c" as {"a", "b", "c"}: option values that list several items.
std::vector<std::string> splitList(const std::string& text);

// Parses "WxH" such as "1280x720".
core::Result<std::pair<int, int>> parseSize(const std::string& text, const std::string& what);

using CommandFunction = int (*)(const Args&);

struct Command {
  std::string name;
  std::string summary;
  CommandFunction run;
  std::vector<std::string> flagNames;  // options that take no value
};

struct Registration {
  Registration(std::string name, std::string summary, CommandFunction run,
               std::vector<std::string> flagNames = {});
};

const std::map<std::string, Command>& commands();

// Prints "fovea NAME: message" to stderr and returns the exit code 1.
int reportError(const std::string& command, const core::Error& error);

}  // namespace fovea::cli
