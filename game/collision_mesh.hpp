#pragma once
// The scene's triangles in world space for the walker's collision, bucketed
// in a uniform XZ grid so a query looks at the few triangles near it rather
// than all ~80k of the cathedral. Static: built once from the meshes at
// load (moving props such as the swinging lamp are out of reach overhead).
#include <array>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/ecs/world.hpp"
#include "engine/scene/scene_assets.hpp"

namespace fovea::game {

struct Triangle {
  std::array<glm::vec3, 3> v;
};

// The point of the triangle closest to p (Ericson, Real-Time Collision
// Detection §5.1.5: Voronoi regions of the vertices, edges and face).
glm::vec3 closestPointOnTriangle(const glm::vec3& p, const Triangle& t);

class CollisionMesh {
 public:
  explicit CollisionMesh(std::vector<Triangle> triangles, float cellM = 1.0f);
  // Every MeshRenderer's triangles, by its entity's world transform.
  static CollisionMesh fromWorld(ecs::World& world, const scene::SceneAssets& assets);

  std::size_t triangleCount() const { return triangles_.size(); }
  // Calls visit(triangle) once for each triangle whose XZ box meets [lo, hi].
  template <class Visit>
  void forEachNear(glm::vec2 lo, glm::vec2 hi, Visit visit) const;

  // Height of the highest surface under (x, z) at or below `fromY`; none over a hole.
  std::optional<float> groundBelow(glm::vec3 from) const;

 private:
  glm::ivec2 cellOf(glm::vec2 xz) const;
  std::vector<Triangle> triangles_;
  float cell_;
  glm::vec2 origin_{0.0f};
  glm::ivec2 cells_{0};
  std::vector<std::vector<std::uint32_t>> buckets_;
  mutable std::vector<std::uint32_t> stamp_;  // per triangle: the query that last saw it
  mutable std::uint32_t query_ = 0;
};

template <class Visit>
void CollisionMesh::forEachNear(glm::vec2 lo, glm::vec2 hi, Visit visit) const {
  if (buckets_.empty()) return;
  const glm::ivec2 a = glm::clamp(cellOf(lo), glm::ivec2(0), cells_ - 1);
  const glm::ivec2 b = glm::clamp(cellOf(hi), glm::ivec2(0), cells_ - 1);
  ++query_;
  for (int z = a.y; z <= b.y; ++z)
    for (int x = a.x; x <= b.x; ++x)
      for (std::uint32_t index : buckets_[static_cast<std::size_t>(z * cells_.x + x)]) {
        if (stamp_[index] == query_) continue;  // in several cells: visit once
        stamp_[index] = query_;
        visit(triangles_[index]);
      }
}

}  // namespace fovea::game
