#include "engine/reference/composite.hpp"

#include <algorithm>
#include <cmath>

#include "engine/reference/octahedral.hpp"

namespace fovea::reference {

glm::dvec3 referenceToneMap(const glm::dvec3& hdr, double exposure) {
  glm::dvec3 out;
  for (int c = 0; c < 3; ++c) {
    const double x = std::isnan(hdr[c]) ? 0.0 : std::max(hdr[c], 0.0);
    out[c] = -std::expm1(-exposure * x);
  }
  return out;
}

double referenceLinearToSrgb(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

glm::dvec3 compositeFinal(const glm::dvec3& hdr, double exposure) {
  const glm::dvec3 mapped = referenceToneMap(hdr, exposure);
  return {referenceLinearToSrgb(mapped.x), referenceLinearToSrgb(mapped.y),
          referenceLinearToSrgb(mapped.z)};
}

double compositeAo(double ao) { return std::clamp(ao, 0.0, 1.0); }

glm::dvec3 compositeNormal(const glm::vec2& octahedral) {
  return glm::dvec3(octahedralDecode(octahedral)) * 0.5 + 0.5;
}

double compositeDepth(double depth, double nearM, double depthScaleM) {
  // z / (z + s) with z = near/depth; written without the division by depth.
  return nearM / (nearM + depthScaleM * std::max(depth, 0.0));
}

glm::dvec3 compositeAlbedo(const glm::dvec3& linearAlbedo) {
  return {referenceLinearToSrgb(linearAlbedo.x), referenceLinearToSrgb(linearAlbedo.y),
          referenceLinearToSrgb(linearAlbedo.z)};
}

std::uint8_t toUnorm8(double value) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(value, 0.0, 1.0) * 255.0));
}

}  // namespace fovea::reference
