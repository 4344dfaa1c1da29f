// `fovea bake IN --out OUT.glb [--target-triangles N] [--up y|z] [--scale S]`:
// a PLY/OBJ/OFF/STL mesh (optionally .gz) cleaned, decimated and written as
// binary glTF (see tools/assets/bake.hpp).
#include <cstdio>

#include "tools/assets/bake.hpp"
#include "tools/assets/number_options.hpp"
#include "tools/cli.hpp"

namespace {

using fovea::cli::reportError;

fovea::core::Result<fovea::assets::BakeOptions> parseOptions(const fovea::cli::Args& args) {
  fovea::assets::BakeOptions options;
  if (args.positional().size() != 1)
    return fovea::core::fail("expected one input mesh file, found ", args.positional().size(),
                             " positional arguments (usage: fovea bake IN --out OUT.glb)");
  options.input = args.positional()[0];
  auto out = args.value("out");
  if (!out) return fovea::core::fail("--out OUT.glb is required");
  options.output = *out;
  if (auto target = args.value("target-triangles")) {
    auto count = fovea::assets::parseCount(*target, "--target-triangles");
    if (!count) return std::unexpected(count.error());
    if (*count == 0) return fovea::core::fail("--target-triangles: expected at least 1, found 0");
    options.targetTriangles = *count;
  }
  const std::string up = args.valueOr("up", "y");
  if (up != "y" && up != "z") return fovea::core::fail("--up: expected y or z, found \"", up, "\"");
  options.up = up == "z" ? fovea::assets::UpAxis::z : fovea::assets::UpAxis::y;
  if (auto scale = args.value("scale")) {
    auto value = fovea::assets::parsePositive(*scale, "--scale");
    if (!value) return std::unexpected(value.error());
    options.scale = *value;
  }
  if (auto used = args.checkAllUsed(); !used) return std::unexpected(used.error());
  return options;
}

int runBake(const fovea::cli::Args& args) {
  auto options = parseOptions(args);
  if (!options) return reportError("bake", options.error());
  auto report = fovea::assets::bakeMeshFile(*options);
  if (!report) return reportError("bake", report.error());
  std::fputs(fovea::assets::describeBake(*options, *report).c_str(), stdout);
  return 0;
}

const fovea::cli::Registration registration{
    "bake", "clean and decimate a PLY/OBJ/OFF/STL mesh into a .glb", runBake};

}  // namespace
