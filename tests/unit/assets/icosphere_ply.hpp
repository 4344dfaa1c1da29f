#pragma once
// Test input for `fovea bake`: a unit icosphere written as PLY, with known
// faults planted in it, so the cleaning counts are known before baking.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::testing {

struct PlyMesh {
  std::vector<glm::dvec3> vertices;
  std::vector<std::vector<std::int64_t>> faces;
};

// Level 0 is the icosahedron (12 vertices, 20 faces); each level splits every
// triangle in four: level 3 has 642 vertices and 1280 faces.
PlyMesh icosphere(int levels);

// What plantFaults adds, counted by hand.
struct PlantedFaults {
  int degenerate = 3;    // two with a repeated vertex, one with three collinear points
  int duplicate = 2;     // one repeated as is, one repeated reversed
  int nonManifold = 1;   // a fin on an edge two faces already share
  int unreferenced = 3;  // one never used, the collinear point, the fin's tip
};
PlyMesh plantFaults(PlyMesh mesh);

std::string asciiPly(const PlyMesh& mesh);
std::string binaryPly(const PlyMesh& mesh);  // little-endian float / int32

}  // namespace fovea::testing
