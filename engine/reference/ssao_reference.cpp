#include "engine/reference/ssao_reference.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "engine/ao/view_position.hpp"

namespace fovea::reference {
namespace {

// Between consecutive frames' noise rotations: π(3 − √5), about 137.5°.
const double goldenAngle = std::numbers::pi * (3.0 - std::sqrt(5.0));

// Duff et al. 2017: an orthonormal frame around a unit normal, stable for all n.
void orthonormalFrame(const glm::dvec3& n, glm::dvec3& t, glm::dvec3& b) {
  const double s = n.z >= 0.0 ? 1.0 : -1.0;
  const double a = -1.0 / (s + n.z);
  const double c = n.x * n.y * a;
  t = {1.0 + s * n.x * n.x * a, s * c, -s * n.x};
  b = {c, s + n.y * n.y * a, -n.y};
}

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Kernel sample i with the ablation's length and elevation band (the
// formulas of ao::ssaoKernelSample otherwise).
glm::dvec3 ablatedSample(int index, const glm::vec3& kernelSample, const SsaoAblation& a) {
  const auto i = static_cast<unsigned>(index);
  glm::dvec3 direction = glm::normalize(glm::dvec3(kernelSample));
  if (a.minElevationZ >= 0.0) {
    const double azimuth = 2.0 * std::numbers::pi * (ao::radicalInverse(i, 2) + 0.125);
    const double zMin2 = a.minElevationZ * a.minElevationZ;
    const double z = std::sqrt(1.0 - ao::radicalInverse(i, 3) * (1.0 - zMin2));
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    direction = {r * std::cos(azimuth), r * std::sin(azimuth), z};
  }
  const double u = ao::radicalInverse(i, 5);
  const double m = ao::ssaoMinSampleLength;
  double length = glm::length(glm::dvec3(kernelSample));
  if (a.length == SsaoSampleLength::uniformVolume)
    length = std::cbrt(m * m * m + (1.0 - m * m * m) * u);
  else if (a.length == SsaoSampleLength::radius)
    length = 1.0;
  return direction * length;
}

core::Result<void> checkSettings(const GBufferView& g, std::span<const glm::vec3> kernel,
                                 const SsaoReferenceSettings& s) {
  if (kernel.empty() || kernel.size() > static_cast<std::size_t>(ao::maxSsaoKernelSize))
    return core::fail("SSAO kernel has ", kernel.size(), " samples, expected 1 to ",
                      ao::maxSsaoKernelSize);
  if (!(s.radiusM > 0.0) || !std::isfinite(s.radiusM))
    return core::fail("SSAO radius ", s.radiusM, " m is not a positive finite number");
  if (!(s.biasM >= 0.0) || !(s.biasDepthFactor >= 0.0) || !std::isfinite(s.biasM) ||
      !std::isfinite(s.biasDepthFactor))
    return core::fail("SSAO bias ", s.biasM, " m + ", s.biasDepthFactor,
                      " x depth must be finite and non-negative");
  if (s.ablation.firstSample < 0 ||
      static_cast<std::size_t>(s.ablation.firstSample) >= kernel.size())
    return core::fail("SSAO ablation: first sample ", s.ablation.firstSample, " is outside [0, ",
                      kernel.size(), ")");
  if (s.perPixelSampleCount.empty()) {
    const std::size_t available = kernel.size() - static_cast<std::size_t>(s.ablation.firstSample);
    if (s.sampleCount < 1 || static_cast<std::size_t>(s.sampleCount) > available)
      return core::fail("SSAO sample count ", s.sampleCount, " is outside [1, ", available, "]");
  } else if (s.perPixelSampleCount.size() != g.depth.size()) {
    return core::fail("per-pixel sample counts hold ", s.perPixelSampleCount.size(),
                      " values, expected ", g.depth.size());
  }
  return {};
}

}  // namespace

core::Result<std::vector<double>> ssaoReference(const GBufferView& g,
                                                const glm::mat4& projectionMatrix,
                                                std::span<const glm::vec3> kernel,
                                                const ao::SsaoNoise& noise,
                                                const SsaoReferenceSettings& s) {
  if (auto ok = checkGBufferView(g); !ok) return std::unexpected(ok.error());
  if (auto ok = checkSettings(g, kernel, s); !ok) return std::unexpected(ok.error());
  auto projection = ao::reversedZProjection(projectionMatrix);
  if (!projection) return std::unexpected(projection.error());
  const glm::dmat4 clipFromView(projectionMatrix);
  const glm::dvec2 size(g.size);
  const SsaoAblation& ablation = s.ablation;
  const int first = ablation.firstSample;
  const auto kernelSize = static_cast<int>(kernel.size()) - first;
  const bool reshape = ablation.length != SsaoSampleLength::kernel || ablation.minElevationZ >= 0.0;

  std::vector<double> ao(g.depth.size(), 1.0);
  for (int y = 0; y < g.size.y; ++y)
    for (int x = 0; x < g.size.x; ++x) {
      const auto index = static_cast<std::size_t>(y) * static_cast<std::size_t>(g.size.x) +
                         static_cast<std::size_t>(x);
      const double depth = g.depth[index];
      if (ao::isSkyDepth(depth)) continue;
      const glm::dvec3 position = ao::viewPositionFromDepth({x, y}, g.size, depth, *projection);
      glm::dvec3 normal(g.normals[index]);
      if (glm::dot(normal, position) > 0.0) normal = -normal;  // face the eye
      glm::dvec3 tangent, bitangent;
      orthonormalFrame(normal, tangent, bitangent);
      const int wanted =
          s.perPixelSampleCount.empty() ? s.sampleCount : s.perPixelSampleCount[index];
      const int count = std::clamp(wanted, 1, kernelSize);
      glm::dvec2 rotation(noise[static_cast<std::size_t>((y & 3) * 4 + (x & 3))]);
      // Frame f's offset into the kernel and extra noise angle, periphery only.
      std::uint64_t offset = 0;
      if (count < kernelSize) {
        offset = (static_cast<std::uint64_t>(s.frameIndex) * static_cast<std::uint64_t>(count)) %
                 static_cast<std::uint64_t>(kernelSize);
        const double angle = static_cast<double>(s.frameIndex) * goldenAngle;
        const double c = std::cos(angle), sn = std::sin(angle);
        rotation = {c * rotation.x - sn * rotation.y, sn * rotation.x + c * rotation.y};
      }
      const glm::dvec3 t = rotation.x * tangent + rotation.y * bitangent;
      const glm::dvec3 b = -rotation.y * tangent + rotation.x * bitangent;

      const double bias = s.biasM + s.biasDepthFactor * -position.z;
      double occlusion = 0.0;
      int used = 0;
      for (int i = 0; i < count; ++i) {
        const int sampleIndex = static_cast<int>((offset + static_cast<std::uint64_t>(i)) %
                                                 static_cast<std::uint64_t>(kernelSize)) +
                                first;
        const glm::vec3& kernelSample = kernel[static_cast<std::size_t>(sampleIndex)];
        const glm::dvec3 k =
            reshape ? ablatedSample(sampleIndex, kernelSample, ablation) : glm::dvec3(kernelSample);
        const glm::dvec3 sample = position + s.radiusM * (k.x * t + k.y * b + k.z * normal);
        const glm::dvec4 clip = clipFromView * glm::dvec4(sample, 1.0);
        if (!(clip.w > 0.0)) continue;
        const glm::dvec2 screen = (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * size;
        if (!(screen.x >= 0.0 && screen.y >= 0.0 && screen.x < size.x && screen.y < size.y))
          continue;
        ++used;
        const auto sx = static_cast<std::size_t>(screen.x), sy = static_cast<std::size_t>(screen.y);
        const std::size_t texel = sy * static_cast<std::size_t>(g.size.x) + sx;
        const double sceneDepth = g.depth[texel];
        if (ao::isSkyDepth(sceneDepth)) continue;
        // The texel's tangent plane met by the eye ray through the sample (see
        // shaders/ssao.frag: the texel centre's depth self-occludes at grazing angles).
        const glm::dvec3 texelPosition = ao::viewPositionFromDepth(
            {static_cast<int>(sx), static_cast<int>(sy)}, g.size, sceneDepth, *projection);
        const glm::dvec3 texelNormal(g.normals[texel]);
        double sceneZ = texelPosition.z;
        const double facing = glm::dot(sample, texelNormal);
        if (ablation.tangentPlane && std::abs(facing) > 1e-6 * glm::length(sample)) {
          const double along = glm::dot(texelPosition, texelNormal) / facing;
          if (along > 0.0) sceneZ = along * sample.z;
        }
        const double range = ablation.rangeCheck ? 1.0 - smoothstep(s.radiusM, 2.0 * s.radiusM,
                                                                    std::abs(position.z - sceneZ))
                                                 : 1.0;
        if (sceneZ >= sample.z + bias) occlusion += range;
      }
      ao[index] = used > 0 ? 1.0 - occlusion / used : 1.0;
    }
  return ao;
}

}  // namespace fovea::reference
