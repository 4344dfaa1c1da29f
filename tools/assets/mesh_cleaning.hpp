#pragma once
// Cleaning a mesh as read from a file into a halfedge triangle mesh: polygons
// are fan-triangulated, then degenerate triangles, duplicate triangles, faces
// OpenMesh cannot add without breaking manifoldness, and vertices no kept face
// uses are removed, and each kind is counted.
#include <cstddef>
#include <string>

#include "engine/core/result.hpp"
#include "tools/assets/mesh_soup.hpp"
#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {

struct CleaningReport {
  std::size_t inputVertices = 0;
  std::size_t inputPolygons = 0;
  std::size_t inputTriangles = 0;        // after fan-triangulating the polygons
  std::size_t degenerateTriangles = 0;   // a repeated vertex or (relatively) zero area
  std::size_t duplicateTriangles = 0;    // the same three vertices as an earlier one
  std::size_t nonManifoldTriangles = 0;  // rejected by OpenMesh's add_face
  std::size_t unreferencedVertices = 0;  // used by no kept triangle
  std::size_t outputVertices = 0;
  std::size_t outputTriangles = 0;
};

struct CleanedMesh {
  TriMesh mesh;
  CleaningReport report;
};

// `source` names the input in errors (the file name).
core::Result<CleanedMesh> cleanMesh(const MeshSoup& soup, const std::string& source);

}  // namespace fovea::assets
