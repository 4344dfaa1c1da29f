#pragma once
// What aoref and bench need from a scene seen by one camera at one
// resolution: the view and projection, the read-back G-buffer (as the CPU
// references take it) and the scene's triangles in view space for Embree.
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/executor.hpp"
#include "engine/reference/ao_raytrace.hpp"
#include "engine/reference/gbuffer_view.hpp"
#include "tools/bench/camera_choice.hpp"

namespace fovea::tools {

struct ViewSetup {
  glm::ivec2 size{0};
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};  // reversed-Z, infinite far plane
};
ViewSetup makeViewSetup(const ChosenCamera& camera, glm::ivec2 size);

// GL row order (bottom row first), as the GPU reads back.
struct CapturedGBuffer {
  glm::ivec2 size{0};
  std::vector<float> depth;
  std::vector<glm::vec2> encodedNormals;  // octahedral, as the RG16F target holds them
  std::vector<glm::vec3> normals;         // decoded from encodedNormals
  reference::GBufferView view() const { return {size, depth, normals}; }
};

// Renders the G-buffer alone (a current GL context is required).
core::Result<CapturedGBuffer> captureGBuffer(LoadedScene& loaded, const ViewSetup& setup,
                                             gpu::ShaderLibrary& shaders,
                                             graph::Executor& executor);

// Every mesh instance's triangles, moved to view space.
core::Result<reference::RayScene> viewSpaceRayScene(LoadedScene& loaded, const glm::mat4& view);

// Rows flipped between GL order and top-first order.
std::vector<float> flipRows(std::span<const float> values, int width, int height);
std::vector<float> toFloats(std::span<const double> values);

}  // namespace fovea::tools
