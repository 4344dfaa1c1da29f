#include "engine/ao/view_position.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::ao {

core::Result<ReversedZProjection> reversedZProjection(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return core::fail("projection has a non-finite entry");
  // Entries that must be exactly as reversedZInfinitePerspective writes them.
  const bool shape = m[0][1] == 0 && m[0][2] == 0 && m[0][3] == 0 && m[1][0] == 0 && m[1][2] == 0 &&
                     m[1][3] == 0 && m[2][2] == 0 && m[2][3] == -1 && m[3][0] == 0 &&
                     m[3][1] == 0 && m[3][3] == 0;
  if (!shape)
    return core::fail(
        "projection is not a reversed-Z infinite perspective (expected w = -z_view, clip z = near "
        "and no other z terms, as scene::reversedZInfinitePerspective makes)");
  if (!(m[0][0] > 0) || !(m[1][1] > 0))
    return core::fail("projection has non-positive x or y scale (", m[0][0], ", ", m[1][1], ")");
  if (!(m[3][2] > 0)) return core::fail("projection has a non-positive near plane (", m[3][2], ")");
  return ReversedZProjection{m[0][0], m[1][1], m[2][0], m[2][1], m[3][2]};
}

bool isSkyDepth(double depth) { return !(depth > skyDepthThreshold); }

double viewZFromDepth(double depth, const ReversedZProjection& p) {
  return -p.nearM / std::min(depth, 1.0);
}

glm::dvec3 viewPositionFromDepth(glm::ivec2 pixel, glm::ivec2 size, double depth,
                                 const ReversedZProjection& p) {
  const double z = viewZFromDepth(depth, p);
  const double ndcX = (pixel.x + 0.5) / size.x * 2.0 - 1.0;
  const double ndcY = (pixel.y + 0.5) / size.y * 2.0 - 1.0;
  // ndc.x·(−z) = xScale·x + xOffset·z  ⇒  x = (−z)(ndc.x + xOffset)/xScale.
  return {-z * (ndcX + p.xOffset) / p.xScale, -z * (ndcY + p.yOffset) / p.yScale, z};
}

}  // namespace fovea::ao
