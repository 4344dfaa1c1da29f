#include "engine/ao/gtao_work.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::ao {
namespace {

// round(α · 2³²) for α = 1/g and 1/g² (g = 1.3247…, the plastic number), and
// for the golden ratio's 0.618…: integer products wrap modulo 2³², which is
// the fractional part in 0.32 fixed point.
constexpr std::uint32_t kR2X = 3242174889u;
constexpr std::uint32_t kR2Y = 2447445414u;
constexpr std::uint32_t kGolden = 2654435769u;

double fixedPointUnit(std::uint32_t v) { return static_cast<double>(v >> 8) * 0x1.0p-24; }

}  // namespace

GtaoWork gtaoWork(int samples) {
  const int n = std::clamp(samples, 1, gtaoMaxSamples);
  GtaoWork work;
  work.slices = (n + 7) / 8;
  // round(n / 2k), halves away from zero, in integers: ⌊(n + k) / 2k⌋.
  work.stepsPerSide = std::max(1, (n + work.slices) / (2 * work.slices));
  return work;
}

double gtaoSliceNoise(glm::ivec2 pixel, std::uint32_t frame) {
  return fixedPointUnit(static_cast<std::uint32_t>(pixel.x) * kR2X +
                        static_cast<std::uint32_t>(pixel.y) * kR2Y + frame * kGolden);
}

double gtaoStepNoise(glm::ivec2 pixel, std::uint32_t frame) {
  return fixedPointUnit(static_cast<std::uint32_t>(pixel.x) * kR2Y +
                        static_cast<std::uint32_t>(pixel.y) * kR2X + frame * kGolden);
}

}  // namespace fovea::ao
