#pragma once
// Axis-aligned bounding box. Starts empty (min = +inf, max = -inf) so that
// extending it by the first point gives that point.
#include <limits>

#include <glm/glm.hpp>

namespace fovea::scene {

struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::infinity()};
  glm::vec3 max{-std::numeric_limits<float>::infinity()};

  bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Aabb& other) {
    if (other.isEmpty()) return;
    extend(other.min);
    extend(other.max);
  }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 size() const { return max - min; }
  // The smallest box holding this box after `matrix` (an affine transform).
  Aabb transformed(const glm::mat4& matrix) const;
};

}  // namespace fovea::scene
