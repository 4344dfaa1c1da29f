#pragma once
// Camera: perspective with reversed Z and an infinite far plane. It looks
// down −Z of its entity's Transform (+Y up), as glTF cameras do.
#include <numbers>

#include <glm/glm.hpp>

#include "engine/ecs/entity.hpp"

namespace fovea::scene {

struct Transform;

struct Camera {
  float verticalFovRad = std::numbers::pi_v<float> / 3.0f;  // 60°
  float nearM = 0.05f;

  glm::mat4 projection(float aspect) const;
};

// The World resource naming the camera that renders.
struct ActiveCamera {
  ecs::Entity entity = ecs::nullEntity;
};

// For glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and depth test GL_GREATER
// with clear depth 0: a view-space point at z = −near gets depth 1, depth is
// near/(−z), so it falls to 0 at infinity. x and y as in gluPerspective.
// aspect = width / height.
glm::mat4 reversedZInfinitePerspective(float verticalFovRad, float aspect, float nearM);

// The inverse of the camera entity's world matrix.
glm::mat4 viewMatrix(const Transform& cameraTransform);

}  // namespace fovea::scene
