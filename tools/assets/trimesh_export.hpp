#pragma once
// A halfedge triangle mesh as the glTF writer's ExportMesh: one glTF vertex per
// mesh vertex with an area-weighted, unit vertex normal, after a change of
// axes and a uniform scale.
#include <glm/glm.hpp>

#include "engine/scene/gltf_export.hpp"
#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {

// `axes` must be a rotation and `scale` positive, so that normals only rotate.
scene::ExportMesh toSmoothExportMesh(const TriMesh& mesh, const glm::dmat3& axes, double scale);

}  // namespace fovea::assets
