// `fovea box --out F.glb [--width M] [--height M] [--depth M]`: the paper's
// five-walled box (floor, ceiling, back and side walls; open towards +Z) that
// the Stanford dragon stands in (assets/scenes/dragon_box.json). Every wall
// faces the inside; the floor is at y = 0.
#include <cmath>
#include <cstdio>

#include "engine/scene/gltf_export.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;

// A quad from its four corners in counter-clockwise order seen from the side
// its normal points to.
scene::ExportNode quad(const std::string& name, glm::vec3 a, glm::vec3 b, glm::vec3 c,
                       glm::vec3 d) {
  scene::ExportNode node;
  node.name = name;
  node.material = 0;
  const glm::vec3 normal = glm::normalize(glm::cross(b - a, d - a));
  node.mesh.positions = {a, b, c, d};
  node.mesh.normals = {normal, normal, normal, normal};
  node.mesh.indices = {0, 1, 2, 0, 2, 3};
  return node;
}

core::Result<void> run(const cli::Args& args) {
  const auto out = args.value("out");
  if (!out) return core::fail("--out FILE.glb is required");
  auto metres = [&](const char* option, float fallback) -> core::Result<float> {
    const auto text = args.value(option);
    if (!text) return fallback;
    char* end = nullptr;
    const double value = std::strtod(text->c_str(), &end);
    if (end == text->c_str() || *end != '\0' || !(value > 0.0) || !(value < 1e4))
      return core::fail("--", option, ": expected a size in metres (0, 10000), found \"", *text,
                        "\"");
    return static_cast<float>(value);
  };
  auto width = metres("width", 2.4f), height = metres("height", 1.6f),
       depth = metres("depth", 2.4f);
  for (const auto* r : {&width, &height, &depth})
    if (!*r) return std::unexpected(r->error());
  if (auto used = args.checkAllUsed(); !used) return used;
  const float x = *width / 2, y = *height, z = *depth / 2;

  scene::ExportScene box;
  box.materials = {{"box walls", {0.75f, 0.73f, 0.7f, 1.0f}, 0.0f, 0.9f, {}}};
  box.nodes = {
      quad("floor", {-x, 0, z}, {x, 0, z}, {x, 0, -z}, {-x, 0, -z}),
      quad("ceiling", {-x, y, -z}, {x, y, -z}, {x, y, z}, {-x, y, z}),
      quad("back wall", {-x, 0, -z}, {x, 0, -z}, {x, y, -z}, {-x, y, -z}),
      quad("left wall", {-x, 0, z}, {-x, 0, -z}, {-x, y, -z}, {-x, y, z}),
      quad("right wall", {x, 0, -z}, {x, 0, z}, {x, y, z}, {x, y, -z}),
  };
  if (auto written = scene::writeGlb(*out, box); !written) return written;
  std::printf("wrote %s: five walls, %.2f x %.2f x %.2f m, open towards +z\n", out->c_str(), *width,
              *height, *depth);
  return {};
}

int runBox(const cli::Args& args) {
  if (auto done = run(args); !done) return cli::reportError("box", done.error());
  return 0;
}

const cli::Registration registration{
    "box", "the dragon's five-walled box: --out F.glb [--width M] [--height M] [--depth M]",
    runBox};

}  // namespace
