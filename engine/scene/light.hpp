#pragma once
// Light: directional, point (with range) or spot. Position and direction come
// from the entity's Transform: it shines down −Z, as KHR_lights_punctual says.
// Intensity units are glTF's: lux for directional, candela for point and spot.
#include <numbers>

#include <glm/glm.hpp>

namespace fovea::scene {

enum class LightType { directional, point, spot };

struct Light {
  LightType type = LightType::point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float rangeM = 0.0f;  // 0: unlimited (inverse-square falloff only)
  float innerConeRad = 0.0f;
  float outerConeRad = std::numbers::pi_v<float> / 4.0f;
};

// World-space direction the light shines in (−Z of its world matrix).
inline glm::vec3 lightDirection(const glm::mat4& world) {
  return glm::normalize(glm::vec3(world * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f)));
}

}  // namespace fovea::scene
