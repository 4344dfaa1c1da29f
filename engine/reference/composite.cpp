#include "engine/reference/composite.hpp"

#include <algorithm>
#include <cmath>

#include "engine/reference/octahedral.hpp"

namespace fovea::reference {

glm::dvec3 referenceToneMap(const glm::dvec3& hdr, double exposure) {
  // Khronos PBR Neutral, from its specification's formula, in double.
  constexpr double compressionStart = 0.76, desaturation = 0.15, span = 1.0 - compressionStart;
  glm::dvec3 x;
  for (int c = 0; c < 3; ++c)
    x[c] = std::isnan(hdr[c]) ? 0.0 : std::clamp(exposure * hdr[c], 0.0, 1e20);
  const double lowest = std::min({x.x, x.y, x.z});
  x -= lowest < 0.08 ? lowest * (1.0 - 6.25 * lowest) : 0.04;
  const double peak = std::max({x.x, x.y, x.z});
  if (peak < compressionStart) return x;
  const double compressed = 1.0 - span * span / (peak - compressionStart + span);
  const double towardsWhite = 1.0 - 1.0 / (desaturation * (peak - compressed) + 1.0);
  return glm::mix(x * (compressed / peak), glm::dvec3(compressed), towardsWhite);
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
