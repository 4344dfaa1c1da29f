#pragma once
// Closed solids for generated models. Primitives emit triangles with plain
// positions; a Solid welds them into an OpenMesh triangle mesh, which proves
// the surface closed and manifold (OpenMesh refuses faces that would break
// that), and fixes the winding so that normals point out of the enclosed volume.
#include <array>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/scene/gltf_export.hpp"
#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {

using Triangle3 = std::array<glm::dvec3, 3>;

// Triangles of one closed surface, before welding. Winding may be either way
// as long as it is consistent; weldSolid picks the outward one.
struct TriangleList {
  std::vector<Triangle3> triangles;
  void add(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    triangles.push_back({a, b, c});
  }
  // Split along a-c.
  void addQuad(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    add(a, b, c);
    add(a, c, d);
  }
};

// Welds equal positions (to 1 micrometre), drops triangles that collapse to a
// line or point by welding (a lathe's poles), and checks the result: every
// face added, no boundary edge, no zero-area face, non-zero volume. Flips all
// faces when the enclosed volume came out negative. `name` is for errors.
core::Result<TriMesh> weldSolid(const TriangleList& list, const std::string& name);

// Sum of signed tetrahedron volumes against the origin; positive when the
// faces wind counter-clockwise seen from outside.
double signedVolume(const TriMesh& mesh);

// Appends the solid to an export mesh with crease-aware normals: faces meeting
// at more than featureAngleRad get separate vertices (a box's edges stay
// sharp, a column's shaft stays smooth).
void appendWithCreaseNormals(const TriMesh& solid, double featureAngleRad, scene::ExportMesh& out);

}  // namespace fovea::assets
