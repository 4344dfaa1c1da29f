#pragma once
// The gaze objective: targets (candles) light up after the gaze rests on
// them for dwellSec without a break. A target counts as looked at when it
// is in front of the camera and its projection lies within radiusPx of the
// gaze. Frame dt is clamped like the walker's, so one stalled frame cannot
// light a candle the player never looked at for long.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::game {

struct DwellSettings {
  double dwellSec = 0.6;
  double radiusPx = 40.0;
  double maxDtSec = 0.1;
};

class DwellObjective {
 public:
  DwellObjective(std::size_t targets, DwellSettings settings = {});

  // screenPx[i]: target i in window pixels, none when behind the camera or
  // off screen. Returns the targets lit by this frame.
  std::vector<std::size_t> update(const std::vector<std::optional<glm::dvec2>>& screenPx,
                                  glm::dvec2 gazePx, bool gazeValid, double dtSec);

  bool lit(std::size_t i) const { return lit_[i]; }
  std::size_t litCount() const;
  std::size_t size() const { return lit_.size(); }
  bool complete() const { return litCount() == size(); }
  double dwellOf(std::size_t i) const { return dwell_[i]; }
  const DwellSettings& settings() const { return settings_; }

 private:
  DwellSettings settings_;
  std::vector<bool> lit_;
  std::vector<double> dwell_;
};

// Window pixels (origin top-left) of a world point, none behind the camera
// or outside the window.
std::optional<glm::dvec2> projectToWindow(const glm::vec3& world, const glm::mat4& viewProjection,
                                          glm::ivec2 size);

}  // namespace fovea::game
