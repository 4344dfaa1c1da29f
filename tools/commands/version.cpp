// `fovea version`: prints the version of the tool.
#include <cstdio>

#include "tools/cli.hpp"

namespace {

int runVersion(const fovea::cli::Args& args) {
  if (auto used = args.checkAllUsed(); !used)
    return fovea::cli::reportError("version", used.error());
  std::printf("fovea 0.1.0\n");
  return 0;
}

const fovea::cli::Registration registration{"version", "print the version", runVersion};

}  // namespace
