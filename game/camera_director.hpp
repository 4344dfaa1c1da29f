#pragma once
// Which camera the player sees: walking (mode 0) or camera path i (mode
// i + 1), and the blend when switching so the view never jumps: for
// blendSec after a switch the pose goes (smoothstep) from where the old
// camera was to where the new one is. Paths play from their start when
// chosen.
#include <string>
#include <vector>

#include "engine/anim/camera_path.hpp"

namespace fovea::game {

class CameraDirector {
 public:
  explicit CameraDirector(const std::vector<anim::CameraPath>& paths, double blendSec = 1.0)
      : paths_(&paths), blendSec_(blendSec) {}

  int modeCount() const { return static_cast<int>(paths_->size()) + 1; }
  int mode() const { return mode_; }
  // `shown` is the pose on screen now: the blend starts from it. An unknown
  // mode is ignored (returns false).
  bool select(int mode, double nowSec, const anim::CameraPose& shown);
  // Switches without a blend (the first camera of a session).
  bool cut(int mode, double nowSec);
  anim::CameraPose pose(double nowSec, const anim::CameraPose& walker) const;
  bool blending(double nowSec) const { return blend_ && nowSec - selectedAt_ < blendSec_; }
  std::string describe() const;

 private:
  const std::vector<anim::CameraPath>* paths_;
  double blendSec_;
  int mode_ = 0;
  double selectedAt_ = -1e9;
  anim::CameraPose from_;
  bool blend_ = false;
};

}  // namespace fovea::game
