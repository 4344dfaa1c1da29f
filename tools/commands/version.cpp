// `fovea version`: prints the version of the tool.
#include <cstdio>

#include "tools/cli.hpp"

namespace {

fovea::cli::Run declareVersion(CLI::App&) {
  return [](const std::string&) {
    std::printf("fovea 0.1.0\n");
    return 0;
  };
}

const fovea::cli::Registration registration{"version", "print the version", declareVersion};

}  // namespace
