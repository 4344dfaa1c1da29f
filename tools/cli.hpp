#pragma once
// The `fovea` CLI: a table of subcommands, parsed by CLI11 (tools/main.cpp).
// A subcommand file registers itself with
//   static const fovea::cli::Registration reg{"name", "one-line summary", declare};
// where declare(CLI::App&) adds the subcommand's options to its CLI11 app
// (typed ones through tools/cli_options.hpp), bound to state owned by the
// Run it returns; main calls that Run once the command line is parsed.
#include <functional>
#include <map>
#include <string>

#include "engine/core/result.hpp"

namespace CLI {
class App;
}

namespace fovea::cli {

// A parsed subcommand's work; returns the process exit code. `commandLine`
// is "fovea COMMAND ARGS…" as typed (arguments with spaces quoted), for
// reports that must say how to reproduce them.
using Run = std::function<int(const std::string& commandLine)>;
using Declare = Run (*)(CLI::App& command);

struct Command {
  std::string name;
  std::string summary;
  Declare declare;
};

struct Registration {
  Registration(std::string name, std::string summary, Declare declare);
};

const std::map<std::string, Command>& commands();

// argv as typed after the program name, for Run's `commandLine`.
std::string commandLine(int argc, const char* const* argv);

// Prints "fovea NAME: message" to stderr and returns the exit code 1.
int reportError(const std::string& command, const core::Error& error);

}  // namespace fovea::cli
