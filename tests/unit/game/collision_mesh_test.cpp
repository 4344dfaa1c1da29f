#include "game/collision_mesh.hpp"

#include <gtest/gtest.h>

using namespace fovea::game;

TEST(ClosestPointOnTriangle, FaceEdgeAndVertexRegions) {
  const Triangle t{{glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(0, 0, 2)}};
  EXPECT_EQ(closestPointOnTriangle({0.5f, 3, 0.5f}, t), glm::vec3(0.5f, 0, 0.5f));  // face
  EXPECT_EQ(closestPointOnTriangle({-1, 1, -1}, t), glm::vec3(0, 0, 0));            // vertex a
  EXPECT_EQ(closestPointOnTriangle({1, 0, -5}, t), glm::vec3(1, 0, 0));             // edge ab
  // Edge bc: from (2,2) the closest point of the hypotenuse x + z = 2 is (1, 1).
  const glm::vec3 p = closestPointOnTriangle({2, 0, 2}, t);
  EXPECT_NEAR(p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.z, 1.0f, 1e-6f);
  // A degenerate triangle (all three points in a line) still gives a point on it.
  const Triangle line{{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(2, 0, 0)}};
  EXPECT_EQ(closestPointOnTriangle({1, 1, 0}, line).y, 0.0f);
}

TEST(CollisionMesh, GroundBelowFindsTheHighestSurfaceUnderneath) {
  // A floor at y 0 over [−5, 5]² and a platform at y 0.45 over x ≥ 1.
  std::vector<Triangle> tris = {
      {{glm::vec3(-5, 0, -5), glm::vec3(5, 0, 5), glm::vec3(5, 0, -5)}},
      {{glm::vec3(-5, 0, -5), glm::vec3(-5, 0, 5), glm::vec3(5, 0, 5)}},
      {{glm::vec3(1, 0.45f, -5), glm::vec3(5, 0.45f, 5), glm::vec3(5, 0.45f, -5)}},
      {{glm::vec3(1, 0.45f, -5), glm::vec3(1, 0.45f, 5), glm::vec3(5, 0.45f, 5)}}};
  const CollisionMesh mesh(tris);
  EXPECT_EQ(mesh.triangleCount(), 4u);
  EXPECT_NEAR(*mesh.groundBelow({0, 1, 0}), 0.0f, 1e-6f);
  EXPECT_NEAR(*mesh.groundBelow({2, 1, 0}), 0.45f, 1e-6f);
  EXPECT_NEAR(*mesh.groundBelow({2, 0.3f, 0}), 0.0f, 1e-6f);  // under the platform
  EXPECT_FALSE(mesh.groundBelow({9, 1, 0}));                  // off the edge
  const CollisionMesh empty({});
  EXPECT_FALSE(empty.groundBelow({0, 0, 0}));
}
