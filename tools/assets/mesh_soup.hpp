#pragma once
// A mesh exactly as a file described it, before any cleaning: positions and
// polygons of vertex indices, in file order. No OpenMesh types, so tests and
// generators can build one by hand.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::assets {

struct MeshSoup {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<std::uint32_t>> polygons;
};

}  // namespace fovea::assets
