#pragma once
// `fovea cathedral`: a Sibenik-like cathedral generated with OpenMesh at real
// scale (layout in cathedral_layout.hpp and docs/cathedral.md). Every part is
// a closed, outward-wound solid; the same seed and detail give the same model
// and, through the glTF writer, the same bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/scene/gltf_export.hpp"
#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {

struct CathedralOptions {
  std::uint64_t seed = 1;  // varies candle heights, pew placement, hymn books
  double detail = 1.0;     // scales every segment count; 1 gives about 80,000 triangles
};

struct CathedralPart {
  std::string name;  // the glTF node name, e.g. "column_left_2"
  int material = 0;  // index into CathedralModel::materials
  std::vector<TriMesh> solids;
};

struct CathedralModel {
  std::vector<scene::ExportMaterial> materials;
  std::vector<CathedralPart> parts;
  std::vector<scene::ExportPointLight> lights;  // candle flames and nave lamps
};

core::Result<CathedralModel> generateCathedral(const CathedralOptions& options);

// Parts become nodes (world-space positions, identity transforms), lights
// become KHR_lights_punctual nodes.
scene::ExportScene toExportScene(const CathedralModel& model);

std::size_t triangleCount(const CathedralModel& model);

}  // namespace fovea::assets
