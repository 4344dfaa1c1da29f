#include "engine/anim/camera_path.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::anim {
namespace {

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

std::vector<glm::vec3> positionsOf(const std::vector<CameraKeyframe>& keys) {
  std::vector<glm::vec3> points;
  for (const auto& key : keys) points.push_back(key.position);
  return points;
}

}  // namespace

CameraPath::CameraPath(std::string name, std::vector<CameraKeyframe> keys, SpeedProfile speed,
                       PathEnd end)
    : name_(std::move(name)),
      keys_(std::move(keys)),
      spline_(positionsOf(keys_)),
      speed_(speed),
      end_(end) {}

core::Result<CameraPath> CameraPath::create(std::string name, std::vector<CameraKeyframe> keyframes,
                                            SpeedProfile speed, PathEnd end) {
  const std::string what = "camera path \"" + name + "\"";
  if (keyframes.empty()) return core::fail(what, ": no keyframes");
  std::vector<CameraKeyframe> keys;
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    CameraKeyframe key = keyframes[i];
    if (!std::isfinite(key.timeSec) || !finite(key.position) || !finite(key.orientation))
      return core::fail(what, ": keyframe ", i, " has a value that is not a finite number");
    const float norm = glm::length(key.orientation);
    if (!(norm > 1e-6f)) return core::fail(what, ": keyframe ", i, " has a zero quaternion");
    key.orientation /= norm;
    if (!keys.empty() && key.timeSec < keys.back().timeSec)
      return core::fail(what, ": keyframe ", i, " at ", key.timeSec, " s comes before keyframe ",
                        i - 1, " at ", keys.back().timeSec, " s");
    if (!keys.empty() && key.timeSec == keys.back().timeSec)
      keys.back() = key;  // a duplicated key: the later one wins
    else
      keys.push_back(key);
  }
  return CameraPath(std::move(name), std::move(keys), speed, end);
}

glm::quat CameraPath::orientationAt(double keyTimeSec) const {
  const auto after =
      std::upper_bound(keys_.begin(), keys_.end(), keyTimeSec,
                       [](double t, const CameraKeyframe& key) { return t < key.timeSec; });
  if (after == keys_.begin()) return keys_.front().orientation;
  if (after == keys_.end()) return keys_.back().orientation;
  const auto& a = *(after - 1);
  const auto& b = *after;
  const double u = (keyTimeSec - a.timeSec) / (b.timeSec - a.timeSec);
  return shortestSlerp(a.orientation, b.orientation, static_cast<float>(u));
}

CameraPose CameraPath::at(double timeSec) const {
  const double duration = durationSec();
  if (!(duration > 0.0)) return {keys_.back().position, keys_.back().orientation};
  double x = std::isfinite(timeSec) ? (timeSec - startSec()) / duration : 0.0;
  x = end_ == PathEnd::loop ? x - std::floor(x) : std::clamp(x, 0.0, 1.0);
  const double progress = speed_.distanceAt(x);
  const glm::dvec3 position = spline_.atDistance(progress * spline_.arcLength());
  return {glm::vec3(position), orientationAt(startSec() + progress * duration)};
}

core::Result<const CameraPath*> findCameraPath(const std::vector<CameraPath>& paths,
                                               const std::string& name) {
  std::string names;
  for (const auto& path : paths) {
    if (path.name() == name) return &path;
    names += (names.empty() ? "\"" : ", \"") + path.name() + "\"";
  }
  return core::fail("no camera path \"", name, "\" (the scene has ",
                    names.empty() ? std::string("none") : names, ")");
}

}  // namespace fovea::anim
