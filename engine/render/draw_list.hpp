#pragma once
// What the G-buffer pass draws: meshes already on the GPU with their world
// matrix and material values, so the pass needs neither the World nor the
// scene's assets. Built by render::uploadDraws (collect_draws.hpp).
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::gpu {
class Sampler;
class Texture2D;
}  // namespace fovea::gpu

namespace fovea::render {

class GpuMesh;

struct GpuDraw {
  const GpuMesh* mesh = nullptr;
  const gpu::Texture2D* baseColor = nullptr;  // nullptr: drawn with the untextured variant
  glm::mat4 world{1.0f};
  glm::vec3 diffuse{0.0f};
  glm::vec3 specular{0.0f};
  float shininess = 1.0f;
};

struct DrawList {
  std::vector<GpuDraw> draws;                      // visible, untextured first, then by material
  std::size_t culled = 0;                          // MeshRenderers outside the frustum
  const gpu::Sampler* baseColorSampler = nullptr;  // set when a draw has a base colour
};

}  // namespace fovea::render
