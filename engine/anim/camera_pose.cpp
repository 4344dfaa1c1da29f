#include "engine/anim/camera_pose.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace fovea::anim {

glm::mat4 CameraPose::world() const {
  return glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(orientation);
}

glm::quat shortestSlerp(const glm::quat& a, const glm::quat& b, float t) {
  t = std::isfinite(t) ? std::clamp(t, 0.0f, 1.0f) : 0.0f;
  glm::quat target = b;
  float cosine = glm::dot(a, b);
  if (cosine < 0.0f) {  // q and −q are the same rotation: take the short way round
    target = -b;
    cosine = -cosine;
  }
  if (cosine > 0.9995f)  // nearly equal: sin θ → 0, lerp is exact enough and stable
    return glm::normalize(a * (1.0f - t) + target * t);
  const float angle = std::acos(std::min(cosine, 1.0f));
  const float s = std::sin(angle);
  return glm::normalize(a * (std::sin((1.0f - t) * angle) / s) +
                        target * (std::sin(t * angle) / s));
}

CameraPose blendPoses(const CameraPose& from, const CameraPose& to, float w) {
  w = std::isfinite(w) ? std::clamp(w, 0.0f, 1.0f) : 1.0f;
  const float eased = w * w * (3.0f - 2.0f * w);
  return {glm::mix(from.position, to.position, eased),
          shortestSlerp(from.orientation, to.orientation, eased)};
}

}  // namespace fovea::anim
