// `fovea cathedral --out OUT.glb [--seed S] [--detail D]`: generates the
// Sibenik-like cathedral (tools/assets/cathedral.hpp, docs/cathedral.md).
#include <cstdio>
#include <filesystem>

#include "engine/core/clock.hpp"
#include "engine/scene/gltf_export.hpp"
#include "tools/assets/cathedral.hpp"
#include "tools/assets/number_options.hpp"
#include "tools/cli.hpp"

namespace {

using fovea::cli::reportError;

int runCathedral(const fovea::cli::Args& args) {
  const fovea::core::Stopwatch clock;
  fovea::assets::CathedralOptions options;
  auto out = args.value("out");
  if (auto seed = args.value("seed")) {
    auto value = fovea::assets::parseCount(*seed, "--seed");
    if (!value) return reportError("cathedral", value.error());
    options.seed = *value;
  }
  if (auto detail = args.value("detail")) {
    auto value = fovea::assets::parsePositive(*detail, "--detail");
    if (!value) return reportError("cathedral", value.error());
    options.detail = *value;
  }
  if (auto used = args.checkAllUsed(); !used) return reportError("cathedral", used.error());
  if (!out) return reportError("cathedral", {"--out OUT.glb is required"});
  if (!args.positional().empty())
    return reportError("cathedral",
                       {"takes no positional arguments (usage: fovea cathedral --out OUT.glb)"});

  auto model = fovea::assets::generateCathedral(options);
  if (!model) return reportError("cathedral", model.error());
  const auto scene = fovea::assets::toExportScene(*model);
  if (auto written = fovea::scene::writeGlb(*out, scene); !written)
    return reportError("cathedral", written.error());
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(*out, ec);
  std::printf(
      "cathedral %s: seed %llu, detail %g: %zu triangles in %zu nodes, %zu lights, %zu "
      "materials, %.2f MB, %.2f s\n",
      out->c_str(), static_cast<unsigned long long>(options.seed), options.detail,
      fovea::assets::triangleCount(*model), scene.nodes.size(), scene.lights.size(),
      scene.materials.size(), static_cast<double>(bytes) / 1e6, clock.elapsedSec());
  return 0;
}

const fovea::cli::Registration registration{
    "cathedral", "generate the Sibenik-like cathedral as a .glb", runCathedral};

}  // namespace
