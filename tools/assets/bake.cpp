#include "tools/assets/bake.hpp"

#include <cmath>
#include <cstdio>

#include "engine/core/clock.hpp"
#include "engine/scene/gltf_export.hpp"
#include "tools/assets/decimation.hpp"
#include "tools/assets/mesh_reader.hpp"
#include "tools/assets/trimesh_export.hpp"

namespace fovea::assets {
namespace {

// glTF is y-up. A z-up input (most scanners, CAD, Blender exports of the
// Stanford models) turns -90 degrees about x: (x, y, z) -> (x, z, -y).
glm::dmat3 axesToYUp(UpAxis up) {
  if (up == UpAxis::y) return glm::dmat3(1.0);
  // Columns are the images of the x, y and z axes.
  return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0));
}

scene::ExportMaterial bakedMaterial() {
  scene::ExportMaterial material;
  material.name = "baked_default";
  material.baseColor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  material.metallic = 0.0f;
  material.roughness = 0.6f;
  return material;
}

}  // namespace

core::Result<BakeReport> bakeMeshFile(const BakeOptions& options) {
  if (!(options.scale > 0.0) || !std::isfinite(options.scale))
    return core::fail("scale ", options.scale, " is not a positive finite number");
  BakeReport report;
  const core::Stopwatch total;

  core::Stopwatch step;
  auto soup = readMeshFile(options.input);
  if (!soup) return std::unexpected(soup.error());
  report.readSec = step.elapsedSec();

  step.restart();
  auto cleaned = cleanMesh(*soup, options.input.string());
  if (!cleaned) return std::unexpected(cleaned.error());
  report.cleaning = cleaned->report;
  report.cleanSec = step.elapsedSec();
  soup = {};  // the raw copy of a scan is large; it is no longer needed

  step.restart();
  auto& mesh = cleaned->mesh;
  report.trianglesBeforeDecimation = mesh.n_faces();
  if (options.targetTriangles)
    decimateToTriangles(mesh, *options.targetTriangles, options.maxNormalDeviationDeg);
  report.decimateSec = step.elapsedSec();

  step.restart();
  scene::ExportScene exportScene;
  exportScene.generator = "fovea bake";
  exportScene.materials.push_back(bakedMaterial());
  scene::ExportNode node;
  node.name = options.input.filename().string();
  node.name = node.name.substr(0, node.name.find('.'));  // dragon_vrip.ply.gz -> dragon_vrip
  if (node.name.empty()) node.name = "mesh";
  node.material = 0;
  node.mesh = toSmoothExportMesh(mesh, axesToYUp(options.up), options.scale);
  report.trianglesOut = node.mesh.indices.size() / 3;
  report.verticesOut = node.mesh.positions.size();
  report.boundsMin = report.boundsMax = glm::dvec3(node.mesh.positions[0]);
  for (const auto& p : node.mesh.positions) {
    report.boundsMin = glm::min(report.boundsMin, glm::dvec3(p));
    report.boundsMax = glm::max(report.boundsMax, glm::dvec3(p));
  }
  exportScene.nodes.push_back(std::move(node));
  if (auto written = scene::writeGlb(options.output, exportScene); !written)
    return std::unexpected(written.error());
  report.writeSec = step.elapsedSec();
  report.totalSec = total.elapsedSec();
  return report;
}

std::string describeBake(const BakeOptions& options, const BakeReport& report) {
  const auto& c = report.cleaning;
  const glm::dvec3 size = report.boundsMax - report.boundsMin;
  std::string text = core::concat(
      "input   ", options.input.string(), ": ", c.inputVertices, " vertices, ", c.inputPolygons,
      " faces, ", c.inputTriangles, " triangles\n", "cleaned removed ", c.degenerateTriangles,
      " degenerate, ", c.duplicateTriangles, " duplicate, ", c.nonManifoldTriangles,
      " non-manifold triangles and ", c.unreferencedVertices, " unreferenced vertices -> ",
      c.outputTriangles, " triangles\n", "output  ", options.output.string(), ": ",
      report.trianglesOut, " triangles, ", report.verticesOut, " vertices");
  if (options.targetTriangles && report.trianglesOut > *options.targetTriangles)
    text += core::concat(" (target ", *options.targetTriangles,
                         " not reached: the normal-deviation guard refused further collapses)");
  char bounds[256];
  std::snprintf(bounds, sizeof(bounds),
                "\nbounds  min (%.4f, %.4f, %.4f) max (%.4f, %.4f, %.4f) size %.4f x %.4f x %.4f m",
                report.boundsMin.x, report.boundsMin.y, report.boundsMin.z, report.boundsMax.x,
                report.boundsMax.y, report.boundsMax.z, size.x, size.y, size.z);
  text += bounds;
  char times[256];
  std::snprintf(
      times, sizeof(times), "\ntime    %.2f s (read %.2f, clean %.2f, decimate %.2f, write %.2f)\n",
      report.totalSec, report.readSec, report.cleanSec, report.decimateSec, report.writeSec);
  text += times;
  return text;
}

}  // namespace fovea::assets
