#pragma once
// One key of a camera path: where the camera is and how it is turned at a
// time. Scene files hold camera paths as lists of these (scene/ reads them
// from JSON); anim/ knows nothing of scenes.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace fovea::anim {

struct CameraKeyframe {
  double timeSec = 0.0;
  glm::vec3 position{0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
};

}  // namespace fovea::anim
