#include "engine/scene/aabb.hpp"

#include <cmath>

namespace fovea::scene {

Aabb Aabb::transformed(const glm::mat4& matrix) const {
  if (isEmpty()) return {};
  // Centre and half-extent form (Arvo): the new half-extent along row r is
  // the sum over columns c of |M[c][r]| times the old half-extent along c.
  const glm::vec3 c = center();
  const glm::vec3 e = 0.5f * size();
  const glm::vec3 newCenter = glm::vec3(matrix * glm::vec4(c, 1.0f));
  glm::vec3 newExtent{0.0f};
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) newExtent[r] += std::abs(matrix[col][r]) * e[col];
  }
  return Aabb{newCenter - newExtent, newCenter + newExtent};
}

}  // namespace fovea::scene
