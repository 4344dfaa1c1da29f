#include "engine/scene/mesh_data.hpp"

#include <cassert>

namespace fovea::scene {

// In double: the cross product of float positions far from the origin
// (1e20 and more) overflows float, and inf / inf would make the normal NaN.
void computeAreaWeightedNormals(MeshData& mesh) {
  std::vector<glm::dvec3> sums(mesh.vertices.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t];
    const std::uint32_t i1 = mesh.indices[t + 1];
    const std::uint32_t i2 = mesh.indices[t + 2];
    assert(i0 < sums.size() && i1 < sums.size() && i2 < sums.size());
    const glm::dvec3 a(mesh.vertices[i0].position);
    const glm::dvec3 b(mesh.vertices[i1].position);
    const glm::dvec3 c(mesh.vertices[i2].position);
    const glm::dvec3 weighted = glm::cross(b - a, c - a);
    sums[i0] += weighted;
    sums[i1] += weighted;
    sums[i2] += weighted;
  }
  for (std::size_t v = 0; v < sums.size(); ++v) {
    const double length = glm::length(sums[v]);
    mesh.vertices[v].normal =
        length > 0.0 ? glm::vec3(sums[v] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
  }
}

void computeBounds(MeshData& mesh) {
  mesh.bounds = Aabb{};
  for (const Vertex& v : mesh.vertices) mesh.bounds.extend(v.position);
}

}  // namespace fovea::scene
