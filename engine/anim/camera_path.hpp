#pragma once
// A keyframed camera path (a scene file's `camera_paths` entry, or any keys):
// positions on a centripetal Catmull-Rom spline travelled at constant speed
// (arc-length reparameterisation) with an ease-in/out speed profile;
// orientations by shortest-arc slerp between the keys.
//
// The keys' times set the duration and when each orientation is reached;
// the eased clock drives both, so the camera starts and stops gently in
// position and in rotation alike. Position follows distance rather than the
// key times, so uneven key spacing never makes the camera lurch.
//
// Degenerate input is handled rather than rejected: one key is a still
// camera; duplicated keys (same time) keep the last; keys closer than 1 mm
// share one spline point (a turn on the spot still rotates over its time).
#include <string>
#include <vector>

#include "engine/anim/camera_keyframe.hpp"
#include "engine/anim/camera_pose.hpp"
#include "engine/anim/centripetal_spline.hpp"
#include "engine/anim/speed_profile.hpp"
#include "engine/core/result.hpp"

namespace fovea::anim {

enum class PathEnd { clamp, loop };

class CameraPath {
 public:
  // Errors (naming the path): no keyframes, a non-finite value, times that decrease.
  static core::Result<CameraPath> create(std::string name, std::vector<CameraKeyframe> keyframes,
                                         SpeedProfile speed = {}, PathEnd end = PathEnd::clamp);

  const std::string& name() const { return name_; }
  double startSec() const { return keys_.front().timeSec; }
  double durationSec() const { return keys_.back().timeSec - keys_.front().timeSec; }
  double lengthM() const { return spline_.arcLength(); }
  const CentripetalSpline& spline() const { return spline_; }
  const SpeedProfile& speed() const { return speed_; }

  // The pose at a time on the keys' clock; before the start or after the end
  // it is clamped (PathEnd::clamp) or wrapped (PathEnd::loop). NaN → the start.
  CameraPose at(double timeSec) const;

 private:
  CameraPath(std::string name, std::vector<CameraKeyframe> keys, SpeedProfile speed, PathEnd end);
  glm::quat orientationAt(double keyTimeSec) const;

  std::string name_;
  std::vector<CameraKeyframe> keys_;
  CentripetalSpline spline_;
  SpeedProfile speed_;
  PathEnd end_;
};

// Finds a path by name in a list; the error lists the names there are.
core::Result<const CameraPath*> findCameraPath(const std::vector<CameraPath>& paths,
                                               const std::string& name);

}  // namespace fovea::anim
