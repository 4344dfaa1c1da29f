#pragma once
// CPU mesh: interleaved vertices (position, normal, UV; 32 bytes each) and
// 32-bit triangle-list indices. engine/gpu uploads it once into one vertex
// buffer and one index buffer (see docs/scene-files.md, "GPU mesh").
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/aabb.hpp"

namespace fovea::scene {

struct Vertex {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 32, "Vertex is uploaded as is: 3 + 3 + 2 floats, no padding");

struct MeshData {
  std::string name;
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // triangle list, 3 per triangle
  bool hasUvs = false;                 // without UVs a texture cannot be sampled
  Aabb bounds;                         // of the positions, in mesh space

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// Vertex normals as the area-weighted sum of the normals of the triangles
// around each vertex (the unnormalised cross product already carries twice
// the area). A vertex in no non-degenerate triangle gets +Z.
void computeAreaWeightedNormals(MeshData& mesh);
void computeBounds(MeshData& mesh);

}  // namespace fovea::scene
