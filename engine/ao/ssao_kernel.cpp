#include "engine/ao/ssao_kernel.hpp"

#include <cmath>
#include <numbers>

namespace fovea::ao {

double radicalInverse(unsigned index, unsigned base) {
  double scale = 1.0, value = 0.0;
  for (; index > 0; index /= base) {
    scale /= base;
    value += scale * (index % base);
  }
  return value;
}

glm::vec3 ssaoKernelSample(int index) {
  const auto i = static_cast<unsigned>(index);
  // The 1/8 turn keeps base-2 azimuths off the quadrant boundaries: the first
  // four samples sit at 22.5°, 202.5°, 112.5° and 292.5°, one per quadrant.
  const double azimuth = 2.0 * std::numbers::pi * (radicalInverse(i, 2) + 0.125);
  // Cosine-weighted over the band z ∈ [zMin, 1]: z² uniform in [zMin², 1].
  const double zMin2 = ssaoMinElevationZ * ssaoMinElevationZ;
  const double z = std::sqrt(1.0 - radicalInverse(i, 3) * (1.0 - zMin2));
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double u = radicalInverse(i, 5);
  const double length = ssaoMinSampleLength + (1.0 - ssaoMinSampleLength) * u * u;
  return glm::vec3(glm::dvec3(r * std::cos(azimuth), r * std::sin(azimuth), z) * length);
}

core::Result<std::vector<glm::vec3>> ssaoKernel(int size) {
  if (size < 1 || size > maxSsaoKernelSize)
    return core::fail("SSAO kernel size ", size, " is outside [1, ", maxSsaoKernelSize, "]");
  std::vector<glm::vec3> kernel;
  kernel.reserve(static_cast<std::size_t>(size));
  for (int i = 0; i < size; ++i) kernel.push_back(ssaoKernelSample(i));
  return kernel;
}

int bayer4(int x, int y) {
  constexpr int bayer[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
  return bayer[y & 3][x & 3];
}

SsaoNoise ssaoRotationNoise() {
  SsaoNoise noise{};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const double theta = 2.0 * std::numbers::pi * (bayer4(x, y) + 0.5) / 16.0;
      noise[static_cast<std::size_t>(y * 4 + x)] =
          glm::vec2(static_cast<float>(std::cos(theta)), static_cast<float>(std::sin(theta)));
    }
  return noise;
}

}  // namespace fovea::ao
