// `fovea bake IN --out OUT.glb [--target-triangles N] [--up y|z] [--scale S]`:
// a PLY/OBJ/OFF/STL mesh (optionally .gz) cleaned, decimated and written as
// binary glTF (see tools/assets/bake.hpp).
#include <cstdio>
#include <memory>

#include "tools/assets/bake.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;

struct Options {
  assets::BakeOptions bake;
  std::string up = "y";
};

int runBake(Options& o) {
  o.bake.up = o.up == "z" ? assets::UpAxis::z : assets::UpAxis::y;
  auto report = assets::bakeMeshFile(o.bake);
  if (!report) return cli::reportError("bake", report.error());
  std::fputs(assets::describeBake(o.bake, *report).c_str(), stdout);
  return 0;
}

cli::Run declareBake(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("input", o->bake.input, "the mesh: .ply, .obj, .off or .stl, optionally .gz")
      ->required()
      ->type_name("IN");
  app.add_option("--out", o->bake.output, "the binary glTF to write")
      ->required()
      ->type_name("OUT.glb");
  cli::addWholeNumber(app, "--target-triangles", o->bake.targetTriangles, 1,
                      std::numeric_limits<long long>::max(),
                      "decimate to this many triangles (default: no decimation)");
  cli::addChoice(app, "--up", o->up, {"y", "z"}, "the input's up axis (the output's is y)");
  cli::addPositiveNumber(app, "--scale", o->bake.scale, std::numeric_limits<double>::infinity(),
                         "input units to metres", "S");
  return [o](const std::string&) { return runBake(*o); };
}

const cli::Registration registration{
    "bake", "clean and decimate a PLY/OBJ/OFF/STL mesh into a .glb", declareBake};

}  // namespace
