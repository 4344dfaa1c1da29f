#include "game/dwell_objective.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::game {

DwellObjective::DwellObjective(std::size_t targets, DwellSettings settings)
    : settings_(settings), lit_(targets, false), dwell_(targets, 0.0) {}

std::vector<std::size_t> DwellObjective::update(
    const std::vector<std::optional<glm::dvec2>>& screenPx, glm::dvec2 gazePx, bool gazeValid,
    double dtSec) {
  const double dt = std::isfinite(dtSec) ? std::clamp(dtSec, 0.0, settings_.maxDtSec) : 0.0;
  std::vector<std::size_t> newlyLit;
  for (std::size_t i = 0; i < lit_.size(); ++i) {
    if (lit_[i]) continue;
    const bool looked = gazeValid && i < screenPx.size() && screenPx[i] &&
                        glm::distance(*screenPx[i], gazePx) <= settings_.radiusPx;
    dwell_[i] = looked ? dwell_[i] + dt : 0.0;  // a glance away starts the dwell again
    if (dwell_[i] >= settings_.dwellSec - 1e-9) {
      lit_[i] = true;
      newlyLit.push_back(i);
    }
  }
  return newlyLit;
}

std::size_t DwellObjective::litCount() const {
  return static_cast<std::size_t>(std::count(lit_.begin(), lit_.end(), true));
}

std::optional<glm::dvec2> projectToWindow(const glm::vec3& world, const glm::mat4& viewProjection,
                                          glm::ivec2 size) {
  const glm::vec4 clip = viewProjection * glm::vec4(world, 1.0f);
  if (!(clip.w > 1e-6f)) return std::nullopt;
  const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
  if (std::abs(ndc.x) > 1.0 || std::abs(ndc.y) > 1.0) return std::nullopt;
  return glm::dvec2((ndc.x * 0.5 + 0.5) * size.x, (0.5 - ndc.y * 0.5) * size.y);
}

}  // namespace fovea::game
