#include "tools/assets/solid.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include <OpenMesh/Core/System/omstream.hh>

namespace fovea::assets {
namespace {

using GridKey = std::tuple<long long, long long, long long>;

GridKey gridKey(const glm::dvec3& p) {
  constexpr double kCellsPerMetre = 1e6;
  return {std::llround(p.x * kCellsPerMetre), std::llround(p.y * kCellsPerMetre),
          std::llround(p.z * kCellsPerMetre)};
}

glm::dvec3 toGlm(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

void flipAllFaces(TriMesh& mesh) {
  // Rebuilding is the simple way to reverse every face of a halfedge mesh.
  TriMesh flipped;
  for (const auto vh : mesh.vertices()) flipped.add_vertex(mesh.point(vh));
  for (const auto fh : mesh.faces()) {
    std::vector<OpenMesh::VertexHandle> corners;
    for (const auto vh : mesh.fv_range(fh)) corners.push_back(vh);
    flipped.add_face(corners[0], corners[2], corners[1]);
  }
  mesh = std::move(flipped);
}

}  // namespace

double signedVolume(const TriMesh& mesh) {
  double sixTimes = 0.0;
  for (const auto fh : mesh.faces()) {
    glm::dvec3 p[3];
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) p[k++] = toGlm(mesh.point(vh));
    sixTimes += glm::dot(p[0], glm::cross(p[1], p[2]));
  }
  return sixTimes / 6.0;
}

core::Result<TriMesh> weldSolid(const TriangleList& list, const std::string& name) {
  TriMesh mesh;
  std::map<GridKey, OpenMesh::VertexHandle> welded;
  auto vertex = [&](const glm::dvec3& p) {
    auto [it, inserted] = welded.try_emplace(gridKey(p));
    if (inserted) it->second = mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z));
    return it->second;
  };
  std::size_t rejected = 0;
  omerr().disable();
  for (const auto& t : list.triangles) {
    const auto a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    if (a == b || b == c || a == c) continue;  // collapsed on an axis: not a face
    if (!mesh.add_face(a, b, c).is_valid()) ++rejected;
  }
  omerr().enable();
  if (rejected > 0)
    return core::fail("solid '", name, "': ", rejected, " of ", list.triangles.size(),
                      " triangles would make the surface non-manifold or inconsistently wound");
  for (const auto heh : mesh.halfedges())
    if (mesh.is_boundary(heh))
      return core::fail("solid '", name, "': surface is open at (",
                        mesh.point(mesh.to_vertex_handle(heh))[0], ", ",
                        mesh.point(mesh.to_vertex_handle(heh))[1], ", ",
                        mesh.point(mesh.to_vertex_handle(heh))[2], "), expected a closed solid");
  for (const auto fh : mesh.faces()) {
    glm::dvec3 p[3];
    int k = 0;
    for (const auto vh : mesh.fv_range(fh)) p[k++] = toGlm(mesh.point(vh));
    if (glm::length(glm::cross(p[1] - p[0], p[2] - p[0])) < 1e-12)
      return core::fail("solid '", name, "': face ", fh.idx(), " has zero area");
  }
  const double volume = signedVolume(mesh);
  if (std::abs(volume) < 1e-12) return core::fail("solid '", name, "': encloses no volume");
  if (volume < 0.0) flipAllFaces(mesh);
  return mesh;
}

void appendWithCreaseNormals(const TriMesh& solid, double featureAngleRad, scene::ExportMesh& out) {
  TriMesh mesh = solid;  // normals are attributes; the caller's solid stays as it is
  mesh.request_face_normals();
  mesh.request_halfedge_normals();
  mesh.update_face_normals();
  mesh.update_halfedge_normals(featureAngleRad);
  // One output vertex per (mesh vertex, distinct corner normal), in face
  // order, so the same solid always gives the same arrays.
  std::vector<std::vector<std::pair<glm::vec3, std::uint32_t>>> emitted(mesh.n_vertices());
  for (const auto fh : mesh.faces()) {
    for (const auto heh : mesh.fh_range(fh)) {
      const auto vh = mesh.to_vertex_handle(heh);
      const glm::vec3 normal = glm::vec3(glm::normalize(toGlm(mesh.normal(heh))));
      auto& candidates = emitted[vh.idx()];
      std::uint32_t index = 0;
      bool found = false;
      for (const auto& [n, i] : candidates)
        if (glm::dot(n, normal) > 0.99999f) {
          index = i;
          found = true;
          break;
        }
      if (!found) {
        index = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(glm::vec3(toGlm(mesh.point(vh))));
        out.normals.push_back(normal);
        candidates.emplace_back(normal, index);
      }
      out.indices.push_back(index);
    }
  }
}

}  // namespace fovea::assets
