#include "engine/scene/material.hpp"

#include <algorithm>

namespace fovea::scene {

Material phongFromMetallicRoughness(const glm::vec3& baseColor, float metallic, float roughness) {
  metallic = std::clamp(metallic, 0.0f, 1.0f);
  roughness = std::clamp(roughness, 0.0f, 1.0f);
  Material material;
  // Metals have no diffuse term; their base colour tints the reflection.
  material.diffuseColor = baseColor * (1.0f - metallic);
  // 0.04 is the reflectance glTF's BRDF uses for dielectrics.
  material.specularColor = glm::mix(glm::vec3(0.04f), baseColor, metallic);
  // The Blinn-Phong exponent whose lobe matches a Beckmann/GGX lobe of
  // width alpha (Walter et al. 2007): n = 2/alpha^2 - 2, alpha = roughness^2.
  const float alpha = roughness * roughness;
  const float alphaSquared = std::max(alpha * alpha, 1e-6f);
  material.shininess = std::clamp(2.0f / alphaSquared - 2.0f, minShininess, maxShininess);
  return material;
}

}  // namespace fovea::scene
