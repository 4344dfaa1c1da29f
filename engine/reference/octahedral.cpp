#include "engine/reference/octahedral.hpp"

#include <cmath>

#include <glm/gtc/packing.hpp>

namespace fovea::reference {
namespace {

// +1 for 0 (std::copysign would give -1 for -0, the shader's `>= 0.0` gives +1).
float signNotZero(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

}  // namespace

glm::vec2 octahedralEncode(const glm::vec3& n) {
  const float l1 = std::abs(n.x) + std::abs(n.y) + std::abs(n.z);
  if (!(l1 > 1e-30f) || std::isinf(l1)) return glm::vec2(0.0f);
  glm::vec2 p(n.x / l1, n.y / l1);
  if (n.z < 0.0f)
    p = glm::vec2((1.0f - std::abs(p.y)) * signNotZero(p.x),
                  (1.0f - std::abs(p.x)) * signNotZero(p.y));
  return p;
}

glm::vec3 octahedralDecode(const glm::vec2& encoded) {
  const glm::vec2 e = glm::clamp(encoded, glm::vec2(-1.0f), glm::vec2(1.0f));
  glm::vec3 n(e.x, e.y, 1.0f - std::abs(e.x) - std::abs(e.y));
  const float t = std::max(-n.z, 0.0f);
  n.x += n.x >= 0.0f ? -t : t;
  n.y += n.y >= 0.0f ? -t : t;
  return glm::normalize(n);
}

glm::vec2 roundToHalf(const glm::vec2& v) { return glm::unpackHalf2x16(glm::packHalf2x16(v)); }

}  // namespace fovea::reference
