#include "tools/assets/mesh_cleaning.hpp"

#include <algorithm>
#include <array>
#include <unordered_set>

#include <OpenMesh/Core/System/omstream.hh>

namespace fovea::assets {
namespace {

using Triangle = std::array<std::uint32_t, 3>;

// A triangle's vertex set, whatever its winding, as one 96-bit key folded for
// hashing; equality compares the full sorted triple.
struct SortedTriangleHash {
  std::size_t operator()(const Triangle& t) const {
    std::size_t h = t[0];
    h = h * 0x9E3779B97F4A7C15ull ^ t[1];
    h = h * 0x9E3779B97F4A7C15ull ^ t[2];
    return h;
  }
};

Triangle sorted(Triangle t) {
  std::sort(t.begin(), t.end());
  return t;
}

}  // namespace

core::Result<CleanedMesh> cleanMesh(const MeshSoup& soup, const std::string& source) {
  CleanedMesh out;
  auto& report = out.report;
  report.inputVertices = soup.positions.size();
  report.inputPolygons = soup.polygons.size();
  if (soup.positions.empty() || soup.polygons.empty())
    return core::fail(source, ": no vertices or no faces to clean");

  // Zero area at the precision of the file: relative to the triangle's own
  // longest edge, so millimetres and metres are treated alike, and loose
  // enough (1e-6, float rounding of collinear points) that three collinear
  // points stored as floats still count as a line, not a sliver.
  constexpr double kRelativeArea = 1e-6;

  std::vector<Triangle> kept;
  kept.reserve(soup.polygons.size());
  std::unordered_set<Triangle, SortedTriangleHash> seen;
  seen.reserve(soup.polygons.size() * 2);
  for (const auto& polygon : soup.polygons) {
    if (polygon.size() < 3) {  // a face of one or two vertices has no area at all
      ++report.inputTriangles;
      ++report.degenerateTriangles;
      continue;
    }
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      ++report.inputTriangles;
      const Triangle t{polygon[0], polygon[k], polygon[k + 1]};
      const glm::dvec3 a = soup.positions[t[0]], b = soup.positions[t[1]], c = soup.positions[t[2]];
      const double twiceArea = glm::length(glm::cross(b - a, c - a));
      const double longest =
          std::max({glm::distance(a, b), glm::distance(b, c), glm::distance(c, a)});
      if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
          twiceArea <= kRelativeArea * longest * longest) {
        ++report.degenerateTriangles;
        continue;
      }
      if (!seen.insert(sorted(t)).second) {
        ++report.duplicateTriangles;
        continue;
      }
      kept.push_back(t);
    }
  }
  if (kept.empty())
    return core::fail(source, ": all ", report.inputTriangles,
                      " triangles are degenerate or duplicates, nothing is left");

  // Only vertices that a kept triangle uses enter the halfedge mesh.
  std::vector<bool> used(soup.positions.size(), false);
  for (const auto& t : kept)
    for (auto v : t) used[v] = true;
  std::vector<OpenMesh::VertexHandle> handles(soup.positions.size());
  auto& mesh = out.mesh;
  mesh.reserve(soup.positions.size(), kept.size() * 3 / 2, kept.size());
  for (std::size_t v = 0; v < soup.positions.size(); ++v) {
    if (!used[v]) continue;
    const auto& p = soup.positions[v];
    handles[v] = mesh.add_vertex(TriMesh::Point(p.x, p.y, p.z));
  }

  // add_face refuses a face that would make an edge or vertex non-manifold
  // (and says so on omerr, muted here: the count is reported instead).
  omerr().disable();
  for (const auto& t : kept) {
    if (!mesh.add_face(handles[t[0]], handles[t[1]], handles[t[2]]).is_valid())
      ++report.nonManifoldTriangles;
  }
  omerr().enable();

  // Vertices unused from the start, plus those only rejected faces used.
  std::size_t isolated = 0;
  for (const auto vh : mesh.vertices())
    if (mesh.is_isolated(vh)) {
      mesh.delete_vertex(vh, false);
      ++isolated;
    }
  mesh.garbage_collection();
  report.unreferencedVertices =
      static_cast<std::size_t>(std::count(used.begin(), used.end(), false)) + isolated;
  report.outputVertices = mesh.n_vertices();
  report.outputTriangles = mesh.n_faces();
  if (report.outputTriangles == 0)
    return core::fail(source, ": no triangle could be added to a manifold mesh");
  return out;
}

}  // namespace fovea::assets
