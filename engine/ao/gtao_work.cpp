#include "engine/ao/gtao_work.hpp"

#include <algorithm>
#include <cmath>

#include "engine/ao/ssao_kernel.hpp"

namespace fovea::ao {
namespace {

// round(α · 2³²) for α = 1/g and 1/g² (g = 1.3247…, the plastic number), and
// for the golden ratio's 0.618…: integer products wrap modulo 2³², which is
// the fractional part in 0.32 fixed point.
constexpr std::uint32_t kR2X = 3242174889u;
constexpr std::uint32_t kR2Y = 2447445414u;
constexpr std::uint32_t kGolden = 2654435769u;

double fixedPointUnit(std::uint32_t v) { return static_cast<double>(v >> 8) * 0x1.0p-24; }

// stratum/16 + dither/16 + frame·φ, modulo 1, in 0.32 fixed point.
std::uint32_t stratifiedNoise(int stratum, std::uint32_t dither, std::uint32_t frame) {
  return (static_cast<std::uint32_t>(stratum) << 28) + (dither >> 4) + frame * kGolden;
}

}  // namespace

GtaoWork gtaoWork(int samples) {
  const int n = std::clamp(samples, 1, gtaoMaxSamples);
  GtaoWork work;
  work.slices = (n + 31) / 32;
  // round(n / 4k), halves up, in integers: ⌊(n + 2k) / 4k⌋.
  work.stepsPerSide = std::max(1, (n + 2 * work.slices) / (4 * work.slices));
  return work;
}

double gtaoSliceNoise(glm::ivec2 pixel, std::uint32_t frame) {
  const auto bx = static_cast<std::uint32_t>(pixel.x >> 2),
             by = static_cast<std::uint32_t>(pixel.y >> 2);
  return fixedPointUnit(stratifiedNoise(bayer4(pixel.x, pixel.y), bx * kR2X + by * kR2Y, frame));
}

double gtaoStepNoise(glm::ivec2 pixel, std::uint32_t frame) {
  const auto bx = static_cast<std::uint32_t>(pixel.x >> 2),
             by = static_cast<std::uint32_t>(pixel.y >> 2);
  return fixedPointUnit(stratifiedNoise(bayer4(pixel.y, pixel.x), bx * kR2Y + by * kR2X, frame));
}

}  // namespace fovea::ao
