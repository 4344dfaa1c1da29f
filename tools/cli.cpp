#include "tools/cli.hpp"

#include <cstdio>

namespace fovea::cli {
namespace {

std::map<std::string, Command>& registry() {
  static std::map<std::string, Command> table;
  return table;
}

}  // namespace

Registration::Registration(std::string name, std::string summary, Declare declare) {
  registry()[name] = Command{name, std::move(summary), declare};
}

const std::map<std::string, Command>& commands() { return registry(); }

std::string commandLine(int argc, const char* const* argv) {
  std::string line = "fovea";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    line += arg.find_first_of(" \t'\"") == std::string::npos ? " " + arg : " '" + arg + "'";
  }
  return line;
}

int reportError(const std::string& command, const core::Error& error) {
  std::fprintf(stderr, "fovea %s: %s\n", command.c_str(), error.message.c_str());
  return 1;
}

}  // namespace fovea::cli
