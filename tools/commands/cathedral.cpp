// `fovea cathedral --out OUT.glb [--seed S] [--detail D]`: generates the
// Sibenik-like cathedral (tools/assets/cathedral.hpp, docs/cathedral.md).
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/core/clock.hpp"
#include "engine/scene/gltf_export.hpp"
#include "tools/assets/cathedral.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using fovea::cli::reportError;

struct Options {
  fovea::assets::CathedralOptions cathedral;
  std::string out;
};

int runCathedral(const Options& o) {
  const fovea::core::Stopwatch clock;
  const auto& options = o.cathedral;
  auto model = fovea::assets::generateCathedral(options);
  if (!model) return reportError("cathedral", model.error());
  const auto scene = fovea::assets::toExportScene(*model);
  if (auto written = fovea::scene::writeGlb(o.out, scene); !written)
    return reportError("cathedral", written.error());
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(o.out, ec);
  std::printf(
      "cathedral %s: seed %llu, detail %g: %zu triangles in %zu nodes, %zu lights, %zu "
      "materials, %.2f MB, %.2f s\n",
      o.out.c_str(), static_cast<unsigned long long>(options.seed), options.detail,
      fovea::assets::triangleCount(*model), scene.nodes.size(), scene.lights.size(),
      scene.materials.size(), static_cast<double>(bytes) / 1e6, clock.elapsedSec());
  return 0;
}

fovea::cli::Run declareCathedral(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--out", o->out, "the binary glTF to write")->required()->type_name("OUT.glb");
  fovea::cli::addWholeNumber(app, "--seed", o->cathedral.seed, 0,
                             std::numeric_limits<long long>::max(),
                             "varies candle heights, pew placement, hymn books", "S");
  fovea::cli::addPositiveNumber(app, "--detail", o->cathedral.detail,
                                std::numeric_limits<double>::infinity(),
                                "scales every segment count; 1 gives about 80,000 triangles", "D");
  return [o](const std::string&) { return runCathedral(*o); };
}

const fovea::cli::Registration registration{
    "cathedral", "generate the Sibenik-like cathedral as a .glb", declareCathedral};

}  // namespace
