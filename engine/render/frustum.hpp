#pragma once
// CPU view-frustum culling of world-space bounding boxes. The planes are
// taken from the view-projection matrix (Gribb & Hartmann), so any projection
// works; with the engine's reversed-Z infinite projection the far plane
// degenerates to "always in front" and only five planes cull.
#include <array>

#include <glm/glm.hpp>

#include "engine/scene/aabb.hpp"

namespace fovea::render {

struct Frustum {
  // a·x + b·y + c·z + d >= 0 inside; normalised where the normal is not zero.
  std::array<glm::vec4, 6> planes{};
};

// For clip space with z in [0, w] (glClipControl ZERO_TO_ONE), either depth direction.
Frustum frustumFromViewProjection(const glm::mat4& viewProjection);

// False only when the box is certainly outside (entirely behind one plane).
// Conservative near the frustum's corners, as plane tests are. An empty or
// non-finite box is outside: it has nothing to draw or cannot be placed.
bool intersects(const Frustum& frustum, const scene::Aabb& box);

}  // namespace fovea::render
