#pragma once
// The frame's lights in view space, as the lighting pass reads them. Built
// from the World by render::collectSceneLights (collect_lights.hpp), or by
// hand in an engine that has its own scene.
#include <vector>

#include <glm/glm.hpp>

namespace fovea::render {

struct DirectionalLight {
  glm::vec3 directionView{0.0f, 0.0f, -1.0f};  // unit; the way the light travels, view space
  glm::vec3 radiance{1.0f};                    // colour × intensity
};

// A point light, or a spot light when cosOuter > −1.
struct PointLight {
  glm::vec3 positionView{0.0f};
  float rangeM = 0.0f;  // 0: unlimited
  glm::vec3 radiance{1.0f};
  glm::vec3 spotDirectionView{0.0f, 0.0f, -1.0f};
  float cosInner = -1.0f;  // spot: full strength inside the inner cone
  float cosOuter = -2.0f;  // spot: none outside the outer cone; < −1: a point light
};

struct SceneLights {
  std::vector<DirectionalLight>
      directional;                 // the lighting pass takes a few (maxDirectionalLights)
  std::vector<PointLight> points;  // any number (SSBO)
};

}  // namespace fovea::render
