#pragma once
// First-person walking: a capsule (radius 0.3 m, 1.8 m tall, eyes at 1.7 m)
// against the scene's triangles. Horizontal collision uses three spheres
// stacked above the step height, so steps up to stepHeightM are climbed by
// snapping onto the ground instead of blocking; gravity pulls the walker
// down when there is nothing under its feet.
//
// dt is clamped to maxDtSec (a stall or a breakpoint must not teleport the
// walker) and split into sub-steps no longer than maxSubstepM, less than
// the radius, so even the clamped step cannot tunnel through a thin wall.
#include <string>

#include <glm/glm.hpp>

#include "engine/anim/camera_pose.hpp"
#include "engine/core/result.hpp"
#include "game/collision_mesh.hpp"

namespace fovea::game {

struct WalkerSettings {
  float radiusM = 0.3f;
  float heightM = 1.8f;
  float eyeHeightM = 1.7f;
  float stepHeightM = 0.35f;
  float walkSpeed = 1.6f;  // m/s
  float runSpeed = 4.0f;
  float gravity = 9.81f;  // m/s²
  double maxDtSec = 0.1;
  float maxSubstepM = 0.1f;
};

struct WalkInput {
  glm::vec2 move{0.0f};  // x: strafe right, y: forward; each in [−1, 1]
  bool run = false;
  float yawDeltaRad = 0.0f;  // positive turns left
  float pitchDeltaRad = 0.0f;
};

class Walker {
 public:
  Walker(glm::vec3 feet, float yawRad, WalkerSettings settings = {});
  // From a camera pose (eye position and look direction).
  static Walker fromPose(const anim::CameraPose& pose, WalkerSettings settings = {});

  // Pushes the walker out of geometry it starts in; an error when it cannot.
  core::Result<void> settle(const CollisionMesh& mesh);
  void update(const WalkInput& input, double dtSec, const CollisionMesh& mesh);
  bool penetrates(const CollisionMesh& mesh) const;

  anim::CameraPose pose() const;
  glm::vec3 feet() const { return feet_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  bool grounded() const { return grounded_; }

 private:
  bool pushOut(const CollisionMesh& mesh);  // true when something was in the way
  void fall(float dt, const CollisionMesh& mesh);
  WalkerSettings settings_;
  glm::vec3 feet_;
  float yaw_;
  float pitch_ = 0.0f;
  float verticalSpeed_ = 0.0f;
  bool grounded_ = false;
};

}  // namespace fovea::game
