#include <gtest/gtest.h>

#include <cmath>

#include "engine/scene/mesh_data.hpp"

namespace fovea::scene {
namespace {

TEST(MeshData, NormalsAreWeightedByTriangleArea) {
  MeshData mesh;
  // Triangle 0 in the XY plane, area 2, normal +Z; triangle 1 in the XZ plane,
  // area 1/2, normal +Y. They share vertex 0.
  for (glm::vec3 p : {glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(0, 2, 0),
                      glm::vec3(0, 0, 1), glm::vec3(1, 0, 0)}) {
    mesh.vertices.push_back({p, glm::vec3(0), glm::vec2(0)});
  }
  mesh.indices = {0, 1, 2, 0, 3, 4};
  computeAreaWeightedNormals(mesh);
  // Cross products: (0,0,4) and (0,1,0); vertex 0 gets (0,1,4)/√17.
  const float inv = 1.0f / std::sqrt(17.0f);
  EXPECT_NEAR(mesh.vertices[0].normal.x, 0.0f, 1e-6f);
  EXPECT_NEAR(mesh.vertices[0].normal.y, inv, 1e-6f);
  EXPECT_NEAR(mesh.vertices[0].normal.z, 4 * inv, 1e-6f);
  EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, 1));
  EXPECT_EQ(mesh.vertices[3].normal, glm::vec3(0, 1, 0));
}

TEST(MeshData, BoundsCoverAllPositions) {
  MeshData mesh;
  mesh.vertices = {{{1, -2, 3}, {}, {}}, {{-1, 4, 0}, {}, {}}};
  computeBounds(mesh);
  EXPECT_EQ(mesh.bounds.min, glm::vec3(-1, -2, 0));
  EXPECT_EQ(mesh.bounds.max, glm::vec3(1, 4, 3));
}

}  // namespace
}  // namespace fovea::scene
