#pragma once
// Transform: local translation / rotation / scale relative to the parent
// entity (nullEntity for a root), and the world matrix, cached and refreshed
// once a frame by updateWorldTransforms in hierarchy order (parents first).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/ecs/entity.hpp"

namespace fovea::ecs {
class World;
}

namespace fovea::scene {

struct Transform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // (w, x, y, z): identity
  glm::vec3 scale{1.0f};
  ecs::Entity parent = ecs::nullEntity;
  glm::mat4 world{1.0f};  // written by updateWorldTransforms only

  // T · R · S, the glTF order.
  glm::mat4 localMatrix() const;
};

// Splits an affine matrix without shear (what glTF allows) into T, R, S.
// Returns false for a singular matrix.
bool decomposeTrs(const glm::mat4& matrix, Transform& out);

// world = parent.world · local, parents before children. A parent that is
// dead or has no Transform makes the entity a root; so does a parent cycle
// (reported once as a warning, since it is a programming error upstream).
void updateWorldTransforms(ecs::World& world);

}  // namespace fovea::scene
