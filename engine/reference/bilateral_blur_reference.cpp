#include "engine/reference/bilateral_blur_reference.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/ao/view_position.hpp"

namespace fovea::reference {

core::Result<std::vector<double>> bilateralBlurReference(const GBufferView& g,
                                                         const glm::mat4& projectionMatrix,
                                                         std::span<const double> ao,
                                                         const BilateralBlurReferenceSettings& s) {
  if (auto ok = checkGBufferView(g); !ok) return std::unexpected(ok.error());
  if (ao.size() != g.depth.size())
    return core::fail("AO holds ", ao.size(), " values, expected ", g.depth.size());
  if (!(s.relativeDepthThreshold > 0.0) || !std::isfinite(s.relativeDepthThreshold))
    return core::fail("blur depth threshold ", s.relativeDepthThreshold, " is not positive");
  if (!(s.normalThresholdDeg >= 1.0 && s.normalThresholdDeg <= 180.0))
    return core::fail("blur normal threshold ", s.normalThresholdDeg, " deg is outside [1, 180]");
  auto projection = ao::reversedZProjection(projectionMatrix);
  if (!projection) return std::unexpected(projection.error());
  // The shader receives the cosine as a float; round it the same way.
  const double cosThreshold =
      static_cast<float>(std::cos(s.normalThresholdDeg * std::numbers::pi / 180.0));
  const auto at = [&](int x, int y) {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(g.size.x) +
           static_cast<std::size_t>(x);
  };

  std::vector<double> out(ao.begin(), ao.end());
  for (int y = 0; y < g.size.y; ++y)
    for (int x = 0; x < g.size.x; ++x) {
      const double depth = g.depth[at(x, y)];
      if (ao::isSkyDepth(depth)) continue;
      const glm::dvec3 p = ao::viewPositionFromDepth({x, y}, g.size, depth, *projection);
      const glm::dvec3 n(g.normals[at(x, y)]);
      const double tolerance = s.relativeDepthThreshold * -p.z;
      double sum = ao[at(x, y)], weights = 1.0;  // the centre, always weight 1
      for (int qy = y - 2; qy <= y + 1; ++qy)
        for (int qx = x - 2; qx <= x + 1; ++qx) {
          if ((qx == x && qy == y) || qx < 0 || qy < 0 || qx >= g.size.x || qy >= g.size.y)
            continue;
          const double qDepth = g.depth[at(qx, qy)];
          if (ao::isSkyDepth(qDepth)) continue;
          const glm::dvec3 q = ao::viewPositionFromDepth({qx, qy}, g.size, qDepth, *projection);
          const double depthWeight =
              std::clamp(1.0 - std::abs(glm::dot(q - p, n)) / tolerance, 0.0, 1.0);
          const double cosAngle = glm::dot(n, glm::dvec3(g.normals[at(qx, qy)]));
          const double normalWeight =
              std::clamp((cosAngle - cosThreshold) / (1.0 - cosThreshold), 0.0, 1.0);
          sum += depthWeight * normalWeight * ao[at(qx, qy)];
          weights += depthWeight * normalWeight;
        }
      out[at(x, y)] = sum / weights;
    }
  return out;
}

}  // namespace fovea::reference
