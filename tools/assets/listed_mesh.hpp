#pragma once
// What fovea's mesh readers (OFF, PLY, OBJ, STL) hand to mesh_reader.cpp:
// positions and polygons exactly as the file listed them. Indices are 64-bit
// and signed so that a value no vertex has (negative, past the count) reaches
// the final check unchanged, where a reader could not check it itself (a PLY
// whose faces come before its vertices).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::assets {

// The most vertices or faces `fovea bake` accepts: 2^25 = 33,554,432, above
// the largest scanned models in common use (Stanford's Lucy: 14 million
// vertices, 28 million triangles); the soup keeps about 60 bytes a face, so
// 2 GB at the limit. Readers whose formats declare no counts (OBJ, ASCII
// STL) stop at it.
constexpr std::size_t kMaxMeshElements = std::size_t(1) << 25;

struct ListedMesh {
  std::vector<glm::dvec3> positions;
  std::vector<std::vector<std::int64_t>> polygons;
};

}  // namespace fovea::assets
