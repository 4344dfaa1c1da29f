#include "tools/assets/cathedral.hpp"

#include <numbers>

#include "tools/assets/cathedral_parts.hpp"

namespace fovea::assets {
namespace cathedral {

std::vector<scene::ExportMaterial> cathedralMaterials() {
  auto make = [](const char* name, glm::vec3 color, float roughness, float metallic = 0.0f,
                 glm::vec3 emissive = glm::vec3(0.0f)) {
    scene::ExportMaterial m;
    m.name = name;
    m.baseColor = glm::vec4(color, 1.0f);
    m.roughness = roughness;
    m.metallic = metallic;
    m.emissive = emissive;
    return m;
  };
  // In the order of the Material enum.
  return {make("limestone", {0.78f, 0.74f, 0.66f}, 0.85f),
          make("floor_marble", {0.55f, 0.53f, 0.5f}, 0.4f),
          make("dark_oak", {0.3f, 0.18f, 0.1f}, 0.6f),
          make("altar_linen", {0.9f, 0.9f, 0.87f}, 0.9f),
          make("book_cover", {0.45f, 0.06f, 0.05f}, 0.7f),
          make("candle_wax", {0.95f, 0.93f, 0.85f}, 0.5f),
          make("candle_flame", {1.0f, 0.7f, 0.3f}, 1.0f, 0.0f, {1.0f, 0.66f, 0.32f}),
          make("brass", {0.8f, 0.6f, 0.3f}, 0.35f, 1.0f),
          make("lamp_glass", {1.0f, 0.9f, 0.7f}, 0.2f, 0.0f, {1.0f, 0.8f, 0.55f})};
}

void PartList::add(const std::string& part, Material material, TriangleList solid) {
  auto [it, inserted] = index_.try_emplace(part, parts_.size());
  if (inserted) parts_.push_back({part, material, {}});
  parts_[it->second].solids.push_back(std::move(solid));
}

}  // namespace cathedral

core::Result<CathedralModel> generateCathedral(const CathedralOptions& options) {
  if (!(options.detail > 0.0) || options.detail > 16.0)
    return core::fail("--detail ", options.detail, ": expected a number in (0, 16]");
  cathedral::PartList parts;
  CathedralModel model;
  model.materials = cathedral::cathedralMaterials();
  cathedral::SeededRandom random(options.seed);
  cathedral::BuildContext context{parts, model.lights, random, options.detail};
  cathedral::buildStructure(context);
  cathedral::buildFurniture(context);
  cathedral::buildLights(context);

  for (const auto& pending : parts.parts()) {
    CathedralPart part;
    part.name = pending.name;
    part.material = pending.material;
    for (std::size_t i = 0; i < pending.solids.size(); ++i) {
      auto solid = weldSolid(pending.solids[i], core::concat(pending.name, "#", i));
      if (!solid) return core::prefixed(solid.error(), "cathedral: ");
      part.solids.push_back(std::move(*solid));
    }
    model.parts.push_back(std::move(part));
  }
  return model;
}

scene::ExportScene toExportScene(const CathedralModel& model) {
  // Faces meeting at more than 40 degrees keep a hard edge: box corners and
  // column-to-capital steps stay crisp, 32-sided shafts and arches stay round.
  const double featureAngle = 40.0 * std::numbers::pi / 180.0;
  scene::ExportScene out;
  out.generator = "fovea cathedral";
  out.materials = model.materials;
  for (const auto& part : model.parts) {
    scene::ExportNode node;
    node.name = part.name;
    node.material = part.material;
    for (const auto& solid : part.solids) appendWithCreaseNormals(solid, featureAngle, node.mesh);
    out.nodes.push_back(std::move(node));
  }
  out.lights = model.lights;
  return out;
}

std::size_t triangleCount(const CathedralModel& model) {
  std::size_t count = 0;
  for (const auto& part : model.parts)
    for (const auto& solid : part.solids) count += solid.n_faces();
  return count;
}

}  // namespace fovea::assets
