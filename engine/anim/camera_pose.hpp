#pragma once
// Where a camera is and which way it looks, and the blend between two poses
// used when the game switches cameras (so a switch never jumps).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace fovea::anim {

struct CameraPose {
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};  // looks down its −Z, +Y up
  // The camera's world matrix (inverse of the view matrix).
  glm::mat4 world() const;
};

// Shortest-arc slerp of unit quaternions; t outside [0, 1] is clamped.
// Robust for 180° turns (dot 0) and for q and −q (the same rotation).
glm::quat shortestSlerp(const glm::quat& a, const glm::quat& b, float t);

// The pose a fraction w of the way from `from` to `to`, w eased with
// smoothstep so the blend starts and ends without a jolt.
CameraPose blendPoses(const CameraPose& from, const CameraPose& to, float w);

}  // namespace fovea::anim
