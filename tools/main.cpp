// `fovea SUBCOMMAND [options]`: the engine's command-line tool.
#include <cstdio>
#include <string>
#include <vector>

#include "tools/cli.hpp"

namespace {

void printHelp() {
  std::printf("usage: fovea COMMAND [options]\n\ncommands:\n");
  for (const auto& [name, command] : fovea::cli::commands())
    std::printf("  %-12s %s\n", name.c_str(), command.summary.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "help" || std::string(argv[1]) == "--help") {
    printHelp();
    return argc < 2 ? 1 : 0;
  }
  const std::string name = argv[1];
  const auto& table = fovea::cli::commands();
  auto it = table.find(name);
  if (it == table.end()) {
    std::fprintf(stderr, "fovea: unknown command \"%s\"\n\n", name.c_str());
    printHelp();
    return 1;
  }
  std::vector<std::string> rest(argv + 2, argv + argc);
  auto args = fovea::cli::Args::parse(name, rest, it->second.flagNames);
  if (!args) return fovea::cli::reportError(name, args.error());
  return it->second.run(*args);
}
