#pragma once
// Synthetic G-buffers for the SSAO tests: analytic scenes (planes, boxes,
// spheres) ray-cast on the CPU through each pixel centre, written as the
// G-buffer pass would: reversed-Z depth as float, octahedral normals rounded
// to half precision. No mesh rendering is involved.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::test {

struct Plane {
  glm::dvec3 point, normal;  // world space; the normal faces the visible side
};
struct Box {
  glm::dvec3 min, max;
};
struct Sphere {
  glm::dvec3 centre;
  double radius;
};

struct SyntheticScene {
  glm::dvec3 eye{0, 1, 5}, target{0, 0, 0};
  double verticalFovRad = 1.0;
  float nearM = 0.05f;
  // false: normals stored as the float of the analytic normal, not rounded
  // through RG16F (for CPU references checked against exact planes).
  bool roundNormalsToHalf = true;
  std::vector<Plane> planes;
  std::vector<Box> boxes;
  std::vector<Sphere> spheres;
};

struct SyntheticGBuffer {
  glm::ivec2 size{0};
  glm::mat4 projection{1.0f};
  std::vector<float> depth;               // 0 where the ray hits nothing
  std::vector<glm::vec2> encodedNormals;  // half-rounded, as RG16F holds them
  std::vector<glm::vec3> normals;         // decoded from encodedNormals
};

SyntheticGBuffer rayCast(const SyntheticScene& scene, glm::ivec2 size);

}  // namespace fovea::test
