#include "game/camera_director.hpp"

#include <cmath>

namespace fovea::game {

bool CameraDirector::select(int mode, double nowSec, const anim::CameraPose& shown) {
  if (mode < 0 || mode >= modeCount() || mode == mode_) return false;
  mode_ = mode;
  selectedAt_ = nowSec;
  from_ = shown;
  blend_ = true;
  return true;
}

bool CameraDirector::cut(int mode, double nowSec) {
  if (mode < 0 || mode >= modeCount()) return false;
  mode_ = mode;
  selectedAt_ = nowSec;
  blend_ = false;
  return true;
}

anim::CameraPose CameraDirector::pose(double nowSec, const anim::CameraPose& walker) const {
  const double since = nowSec - selectedAt_;
  const anim::CameraPose target =
      mode_ == 0 ? walker
                 : (*paths_)[static_cast<std::size_t>(mode_ - 1)].at(
                       (*paths_)[static_cast<std::size_t>(mode_ - 1)].startSec() + since);
  if (!blending(nowSec) || !(blendSec_ > 0.0)) return target;
  return anim::blendPoses(from_, target, static_cast<float>(std::max(0.0, since) / blendSec_));
}

std::string CameraDirector::describe() const {
  return mode_ == 0 ? std::string("walking")
                    : "path \"" + (*paths_)[static_cast<std::size_t>(mode_ - 1)].name() + "\"";
}

}  // namespace fovea::game
