#include "game/walker.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fovea::game {
namespace {

constexpr float kMaxPitch = 85.0f * std::numbers::pi_v<float> / 180.0f;

bool finite(float v) { return std::isfinite(v); }

}  // namespace

Walker::Walker(glm::vec3 feet, float yawRad, WalkerSettings settings)
    : settings_(settings), feet_(feet), yaw_(yawRad) {}

Walker Walker::fromPose(const anim::CameraPose& pose, WalkerSettings settings) {
  const glm::vec3 forward = pose.orientation * glm::vec3(0, 0, -1);
  Walker walker(pose.position - glm::vec3(0, settings.eyeHeightM, 0),
                std::atan2(-forward.x, -forward.z), settings);
  walker.pitch_ = std::clamp(std::asin(std::clamp(forward.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
  return walker;
}

anim::CameraPose Walker::pose() const {
  const glm::quat orientation =
      glm::angleAxis(yaw_, glm::vec3(0, 1, 0)) * glm::angleAxis(pitch_, glm::vec3(1, 0, 0));
  return {feet_ + glm::vec3(0, settings_.eyeHeightM, 0), orientation};
}

bool Walker::pushOut(const CollisionMesh& mesh) {
  const float r = settings_.radiusM;
  const float heights[3] = {settings_.stepHeightM + r,
                            0.5f * (settings_.stepHeightM + settings_.heightM),
                            settings_.heightM - r};
  bool hit = false;
  for (float h : heights) {
    for (int iteration = 0; iteration < 4; ++iteration) {
      const glm::vec3 centre = feet_ + glm::vec3(0, h, 0);
      float deepest = 0.0f;
      glm::vec3 push(0.0f);
      mesh.forEachNear(glm::vec2(centre.x - r, centre.z - r), glm::vec2(centre.x + r, centre.z + r),
                       [&](const Triangle& t) {
                         const glm::vec3 away = centre - closestPointOnTriangle(centre, t);
                         const glm::vec2 flat(away.x, away.z);
                         const float distance = glm::length(flat);
                         // Only sideways pushes: floors and ceilings are the ground's job.
                         if (std::abs(away.y) > r || distance < 1e-6f || distance >= r) return;
                         if (r - distance > deepest) {
                           deepest = r - distance;
                           push = glm::vec3(flat.x, 0, flat.y) / distance * (r - distance);
                         }
                       });
      if (deepest <= 0.0f) break;
      feet_ += push * 1.001f;
      hit = true;
    }
  }
  return hit;
}

bool Walker::penetrates(const CollisionMesh& mesh) const {
  Walker probe = *this;
  return probe.pushOut(mesh);
}

core::Result<void> Walker::settle(const CollisionMesh& mesh) {
  const glm::vec3 start = feet_;
  for (int round = 0; round < 16 && pushOut(mesh); ++round) {
  }
  if (penetrates(mesh) || glm::distance(start, feet_) > 2.0f * settings_.radiusM)
    return core::fail("the walker's start (", start.x, ", ", start.y, ", ", start.z,
                      ") is inside the scene's geometry; start from another camera");
  fall(0.0f, mesh);
  return {};
}

void Walker::fall(float dt, const CollisionMesh& mesh) {
  verticalSpeed_ -= settings_.gravity * dt;
  float nextY = feet_.y + verticalSpeed_ * dt;
  // The ground reachable from here: anything up to a step above the feet.
  const auto ground = mesh.groundBelow(feet_ + glm::vec3(0, settings_.stepHeightM, 0));
  const bool wasGrounded = grounded_;
  grounded_ = false;
  if (ground) {
    // Walking down a step: stay on the ground instead of hopping off it.
    const bool stepDown =
        wasGrounded && verticalSpeed_ <= 0.0f && feet_.y - *ground <= settings_.stepHeightM;
    if (nextY <= *ground || stepDown) {
      nextY = *ground;
      verticalSpeed_ = 0.0f;
      grounded_ = true;
    }
  }
  feet_.y = nextY;
}

void Walker::update(const WalkInput& input, double dtSec, const CollisionMesh& mesh) {
  if (finite(input.yawDeltaRad))
    yaw_ = std::remainder(yaw_ + input.yawDeltaRad, 2.0f * std::numbers::pi_v<float>);
  if (finite(input.pitchDeltaRad))
    pitch_ = std::clamp(pitch_ + input.pitchDeltaRad, -kMaxPitch, kMaxPitch);
  const double dt = std::isfinite(dtSec) ? std::clamp(dtSec, 0.0, settings_.maxDtSec) : 0.0;
  if (dt <= 0.0) return;
  glm::vec2 move = glm::clamp(input.move, glm::vec2(-1.0f), glm::vec2(1.0f));
  if (!finite(move.x) || !finite(move.y)) move = glm::vec2(0.0f);
  if (glm::length(move) > 1.0f) move = glm::normalize(move);
  const glm::vec3 forward(-std::sin(yaw_), 0.0f, -std::cos(yaw_));
  const glm::vec3 right(std::cos(yaw_), 0.0f, -std::sin(yaw_));
  const float speed = input.run ? settings_.runSpeed : settings_.walkSpeed;
  const glm::vec3 velocity = (forward * move.y + right * move.x) * speed;
  const float distance = glm::length(velocity) * static_cast<float>(dt);
  const int steps = std::max(1, static_cast<int>(std::ceil(distance / settings_.maxSubstepM)));
  const float h = static_cast<float>(dt) / static_cast<float>(steps);
  for (int i = 0; i < steps; ++i) {
    feet_ += velocity * h;
    pushOut(mesh);
    fall(h, mesh);
  }
}

}  // namespace fovea::game
