#include "engine/render/frustum.hpp"

#include <cmath>

namespace fovea::render {

Frustum frustumFromViewProjection(const glm::mat4& m) {
  // Rows of the matrix (glm is column-major: m[column][row]). Computed in
  // double so that a far-away camera does not lose the plane offsets.
  auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::dvec4 x = row(0), y = row(1), z = row(2), w = row(3);
  const std::array<glm::dvec4, 6> raw{w + x, w - x, w + y, w - y, z, w - z};
  Frustum frustum;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    glm::dvec4 plane = raw[i];
    const double length = glm::length(glm::dvec3(plane));
    // The far plane of an infinite projection has a zero normal: keep it as
    // is (d >= 0 then accepts every box) rather than dividing by zero.
    if (length > 0.0) plane /= length;
    frustum.planes[i] = glm::vec4(plane);
  }
  return frustum;
}

bool intersects(const Frustum& frustum, const scene::Aabb& box) {
  if (box.isEmpty()) return false;
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(box.min[axis]) || !std::isfinite(box.max[axis])) return false;
  for (const glm::vec4& plane : frustum.planes) {
    // The corner furthest along the plane normal: if even it is behind, all are.
    const glm::dvec3 positive(plane.x >= 0.0f ? box.max.x : box.min.x,
                              plane.y >= 0.0f ? box.max.y : box.min.y,
                              plane.z >= 0.0f ? box.max.z : box.min.z);
    if (glm::dot(glm::dvec3(plane), positive) + double(plane.w) < 0.0) return false;
  }
  return true;
}

}  // namespace fovea::render
