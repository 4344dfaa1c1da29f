#pragma once
// View-space positions from reversed-Z depth with an infinite far plane
// (scene::reversedZInfinitePerspective), in double precision: the C++ twin of
// shaders/include/view_position.glsl. The matrix is inverted in closed form,
// z = −near/depth, which stays exact as depth → 0 where a general inverse
// matrix would divide by a vanishing w.
#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::ao {

// Depths at or below this (and NaN) are sky: nothing was drawn there.
inline constexpr double skyDepthThreshold = 1e-30;

struct ReversedZProjection {
  double xScale = 1.0, yScale = 1.0;    // P[0][0], P[1][1]
  double xOffset = 0.0, yOffset = 0.0;  // P[2][0], P[2][1] (off-centre frusta)
  double nearM = 0.05;                  // P[3][2]
};

// Checks that `projection` has the reversed-Z infinite form (w = −z, clip z =
// near, no other terms) and extracts its parameters.
core::Result<ReversedZProjection> reversedZProjection(const glm::mat4& projection);

bool isSkyDepth(double depth);
// View z (negative in front of the camera); depths above 1 count as 1.
double viewZFromDepth(double depth, const ReversedZProjection& p);
// `pixel` is the pixel's index (x, y from the bottom row); its centre is used.
glm::dvec3 viewPositionFromDepth(glm::ivec2 pixel, glm::ivec2 size, double depth,
                                 const ReversedZProjection& p);

}  // namespace fovea::ao
