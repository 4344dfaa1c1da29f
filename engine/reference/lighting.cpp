#include "engine/reference/lighting.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/reference/octahedral.hpp"

namespace fovea::reference {
namespace {

using Vec = glm::dvec3;

constexpr double halfCeiling = 65000.0;

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

double smoothStep(double edge0, double edge1, double x) {
  const double t = clamp01((x - edge0) / (edge1 - edge0));
  return t * t * (3.0 - 2.0 * t);
}

struct Surface {
  Vec position, normal, toEye, albedo, specular;
  double shininess = 1.0;
};

// Lambert + normalised Blinn-Phong for unit irradiance arriving along `toLight`.
Vec shade(const Surface& s, const Vec& toLight, bool specular) {
  const double cosine = glm::dot(s.normal, toLight);
  if (cosine <= 0.0) return Vec(0.0);
  Vec result = s.albedo * cosine;
  if (specular) {
    const Vec halfway = s.toEye + toLight;
    const double length = glm::length(halfway);
    if (length * length > 1e-12) {
      const double nDotH = std::max(glm::dot(s.normal, halfway / length), 0.0);
      const double normalisation = (s.shininess + 8.0) / (8.0 * std::numbers::pi);
      result += s.specular * normalisation * std::pow(nDotH, s.shininess) * cosine;
    }
  }
  return result;
}

Vec pointContribution(const Surface& s, const ReferencePointLight& light,
                      const ReferenceLightingParams& params) {
  const Vec offset = Vec(light.positionView) - s.position;
  const double distance2 = glm::dot(offset, offset);
  double falloff = 1.0;
  if (light.rangeM > 0.0f) {
    const double ratio = std::sqrt(distance2) / light.rangeM;
    falloff = std::pow(clamp01(1.0 - std::pow(ratio, 4.0)), 2.0);
    if (falloff <= 0.0) return Vec(0.0);
  }
  const double minimum = params.minLightDistanceM;
  falloff /= std::max(distance2, minimum * minimum);
  const Vec toLight = distance2 > 1e-20 ? offset / std::sqrt(distance2) : s.normal;
  if (light.cosOuter >= -1.0f) {
    const double cosAngle = glm::dot(-toLight, Vec(light.spotDirectionView));
    falloff *= smoothStep(light.cosOuter, std::max<double>(light.cosInner, light.cosOuter + 1e-4),
                          cosAngle);
  }
  return Vec(light.radiance) * falloff * shade(s, toLight, params.specular);
}

}  // namespace

double appliedAo(double ao, double intensity) {
  const double a = clamp01(ao);
  if (intensity == 1.0) return a;
  if (intensity == 0.0) return 1.0;
  return std::pow(a, intensity);
}

double srgbByteToLinear(std::uint8_t value) {
  const double c = value / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

std::vector<glm::vec3> referenceLighting(const CpuGBuffer& g, const ReferenceLightingParams& p) {
  const std::size_t count = static_cast<std::size_t>(g.width) * g.height;
  std::vector<glm::vec3> lit(count);
  const double near = p.projection[3][2];
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * g.width + x;
      const double depth = g.depth[i];
      if (!(depth > 0.0)) {
        lit[i] = p.skyColor;
        continue;
      }
      // Pixel centre in normalised device coordinates, then back through the
      // projection: z = −near/depth, x = −z·(ndc.x + P[2][0]) / P[0][0].
      const double ndcX = (x + 0.5) / g.width * 2.0 - 1.0;
      const double ndcY = (y + 0.5) / g.height * 2.0 - 1.0;
      const double z = -near / depth;
      Surface s;
      s.position = Vec(-z * (ndcX + p.projection[2][0]) / p.projection[0][0],
                       -z * (ndcY + p.projection[2][1]) / p.projection[1][1], z);
      s.normal = Vec(octahedralDecode({g.normals[2 * i], g.normals[2 * i + 1]}));
      s.toEye = glm::normalize(-s.position);
      s.albedo = Vec(srgbByteToLinear(g.albedo[4 * i]), srgbByteToLinear(g.albedo[4 * i + 1]),
                     srgbByteToLinear(g.albedo[4 * i + 2]));
      if (p.specular) {
        s.specular =
            Vec(srgbByteToLinear(g.specular[4 * i]), srgbByteToLinear(g.specular[4 * i + 1]),
                srgbByteToLinear(g.specular[4 * i + 2]));
        s.shininess = std::exp2(g.specular[4 * i + 3] / 255.0 * 11.0);
      }
      const double ao = g.ao.empty() ? 1.0 : appliedAo(g.ao[i], p.aoIntensity);

      Vec direct(0.0);
      for (const auto& light : p.directional)
        direct += Vec(light.radiance) * shade(s, -Vec(light.directionView), p.specular);
      for (const auto& light : p.points) direct += pointContribution(s, light, p);

      Vec color = Vec(p.ambient) * s.albedo * ao + (p.aoOnAllTerms ? direct * ao : direct);
      lit[i] = glm::vec3(glm::min(color, Vec(halfCeiling)));
    }
  return lit;
}

}  // namespace fovea::reference
