#include "engine/scene/camera.hpp"

#include <cassert>
#include <cmath>

#include "engine/scene/transform.hpp"

namespace fovea::scene {

glm::mat4 reversedZInfinitePerspective(float verticalFovRad, float aspect, float nearM) {
  assert(verticalFovRad > 0.0f && aspect > 0.0f && nearM > 0.0f);
  const float f = 1.0f / std::tan(0.5f * verticalFovRad);
  // clip = (f/aspect·x, f·y, near, −z): after the divide by w = −z,
  // depth = near/(−z), 1 at the near plane and → 0 as z → −∞.
  glm::mat4 m(0.0f);
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][3] = -1.0f;
  m[3][2] = nearM;
  return m;
}

glm::mat4 Camera::projection(float aspect) const {
  return reversedZInfinitePerspective(verticalFovRad, aspect, nearM);
}

glm::mat4 viewMatrix(const Transform& cameraTransform) {
  return glm::inverse(cameraTransform.world);
}

}  // namespace fovea::scene
