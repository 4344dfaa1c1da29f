#include "tools/assets/trimesh_export.hpp"

namespace fovea::assets {

scene::ExportMesh toSmoothExportMesh(const TriMesh& mesh, const glm::dmat3& axes, double scale) {
  auto point = [&](OpenMesh::VertexHandle vh) {
    const auto& p = mesh.point(vh);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  // Summing unnormalised face cross products weights each face by its area,
  // so a sliver next to a large face barely tilts the normal.
  std::vector<glm::dvec3> sums(mesh.n_vertices(), glm::dvec3(0.0));
  std::vector<glm::dvec3> anyFaceNormal(mesh.n_vertices(), glm::dvec3(0.0));
  scene::ExportMesh out;
  out.indices.reserve(mesh.n_faces() * 3);
  for (const auto fh : mesh.faces()) {
    OpenMesh::VertexHandle v[3];
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) v[k++] = vh;
    const glm::dvec3 cross = glm::cross(point(v[1]) - point(v[0]), point(v[2]) - point(v[0]));
    for (const auto vh : v) {
      sums[vh.idx()] += cross;
      anyFaceNormal[vh.idx()] = cross;
      out.indices.push_back(static_cast<std::uint32_t>(vh.idx()));
    }
  }
  out.positions.reserve(mesh.n_vertices());
  out.normals.reserve(mesh.n_vertices());
  for (const auto vh : mesh.vertices()) {
    out.positions.push_back(glm::vec3(axes * point(vh) * scale));
    // Faces around a thin fin can cancel exactly; any one face's normal is then
    // better than a zero vector.
    glm::dvec3 n = sums[vh.idx()];
    if (glm::length(n) < 1e-300) n = anyFaceNormal[vh.idx()];
    if (glm::length(n) < 1e-300) n = glm::inverse(axes) * glm::dvec3(0.0, 1.0, 0.0);
    out.normals.push_back(glm::vec3(glm::normalize(axes * n)));
  }
  return out;
}

}  // namespace fovea::assets
