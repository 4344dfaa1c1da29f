// `fovea box --out F.glb [--width M] [--height M] [--depth M]`: the paper's
// five-walled box (floor, ceiling, back and side walls; open towards +Z) that
// the Stanford dragon stands in (assets/scenes/dragon_box.json). Every wall
// faces the inside; the floor is at y = 0.
#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/scene/gltf_export.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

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

struct Options {
  std::string out;
  float width = 2.4f, height = 1.6f, depth = 2.4f;
};

core::Result<void> run(const Options& o) {
  const float x = o.width / 2, y = o.height, z = o.depth / 2;

  scene::ExportScene box;
  box.materials = {{"box walls", {0.75f, 0.73f, 0.7f, 1.0f}, 0.0f, 0.9f, {}}};
  box.nodes = {
      quad("floor", {-x, 0, z}, {x, 0, z}, {x, 0, -z}, {-x, 0, -z}),
      quad("ceiling", {-x, y, -z}, {x, y, -z}, {x, y, z}, {-x, y, z}),
      quad("back wall", {-x, 0, -z}, {x, 0, -z}, {x, y, -z}, {-x, y, -z}),
      quad("left wall", {-x, 0, z}, {-x, 0, -z}, {-x, y, -z}, {-x, y, z}),
      quad("right wall", {x, 0, -z}, {x, 0, z}, {x, y, z}, {x, y, -z}),
  };
  if (auto written = scene::writeGlb(o.out, box); !written) return written;
  std::printf("wrote %s: five walls, %.2f x %.2f x %.2f m, open towards +z\n", o.out.c_str(),
              o.width, o.height, o.depth);
  return {};
}

cli::Run declareBox(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--out", o->out, "the binary glTF to write")->required()->type_name("F.glb");
  cli::addPositiveNumber(app, "--width", o->width, 1e4, "inside width in metres (x)", "M");
  cli::addPositiveNumber(app, "--height", o->height, 1e4, "inside height in metres (y)", "M");
  cli::addPositiveNumber(app, "--depth", o->depth, 1e4, "inside depth in metres (z)", "M");
  return [o](const std::string&) {
    if (auto done = run(*o); !done) return cli::reportError("box", done.error());
    return 0;
  };
}

const cli::Registration registration{"box", "the dragon's five-walled box as a .glb", declareBox};

}  // namespace
