#pragma once
// Phong material, the model the lighting pass implements. glTF's
// metallic-roughness is converted by phongFromMetallicRoughness (mapping in
// docs/scene-files.md, "Materials").
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/scene/scene_handles.hpp"

namespace fovea::scene {

struct Material {
  std::string name;
  glm::vec3 diffuseColor{0.8f};
  // Multiplied with diffuseColor when present.
  std::optional<TextureHandle> diffuseTexture;
  glm::vec3 specularColor{0.04f};
  float shininess = 32.0f;  // Blinn-Phong exponent
};

inline constexpr float minShininess = 1.0f;
inline constexpr float maxShininess = 2048.0f;

// diffuse = base·(1 − metallic); specular = mix(0.04, base, metallic);
// shininess = 2/α² − 2 with α = roughness², clamped to [1, 2048].
Material phongFromMetallicRoughness(const glm::vec3& baseColor, float metallic, float roughness);

}  // namespace fovea::scene
