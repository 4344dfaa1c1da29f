#pragma once
// A read-back (or synthetic) G-buffer on the CPU, as the SSAO and blur
// references take it: rows in GL order (row 0 at the bottom), depth as the
// DEPTH32F texture holds it, normals already decoded to unit vectors.
#include <span>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::reference {

struct GBufferView {
  glm::ivec2 size{0};
  std::span<const float> depth;        // reversed-Z, 0 = sky
  std::span<const glm::vec3> normals;  // view space, unit length
};

// Fails on an empty size or arrays that do not hold size.x × size.y values.
core::Result<void> checkGBufferView(const GBufferView& gbuffer);

}  // namespace fovea::reference
