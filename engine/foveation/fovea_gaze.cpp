#include "engine/foveation/fovea_gaze.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace fovea::foveation {

std::optional<glm::dvec2> renderableGazePx(glm::dvec2 positionPx, glm::dvec2 centrePx) {
  if (!std::isfinite(positionPx.x) || !std::isfinite(positionPx.y)) return std::nullopt;
  // Scale first: the length of a 1e300 px offset overflows double.
  const glm::dvec2 offset = positionPx - centrePx;
  const double largest = std::max(std::abs(offset.x), std::abs(offset.y));
  if (largest <= kFarthestGazePx / 2.0) return positionPx;  // sqrt(2) * largest is within reach
  const glm::dvec2 direction = offset / largest;
  const double distance = largest * glm::length(direction);
  if (distance <= kFarthestGazePx) return positionPx;
  return centrePx + direction * (kFarthestGazePx / glm::length(direction));
}

}  // namespace fovea::foveation
