#include "engine/foveation/sample_budget.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

namespace fovea::foveation {

SampleBudget makeSampleBudget(const DisplayGeometry& display, glm::dvec2 gazePx,
                              const FoveationSettings& settings) {
  assert(settings.validate("sample budget").has_value());
  SampleBudget budget;
  budget.cmPerPx =
      glm::vec2(display.widthCm / display.renderPx.x, display.heightCm / display.renderPx.y);
  budget.halfSizePx = glm::vec2(glm::dvec2(display.renderPx) * 0.5);
  budget.distanceCm = static_cast<float>(display.viewingDistanceCm);
  // The gaze goes through the same float formula as a pixel centre would.
  const float gx = (static_cast<float>(gazePx.x) - budget.halfSizePx.x) * budget.cmPerPx.x;
  const float gy = (budget.halfSizePx.y - static_cast<float>(gazePx.y)) * budget.cmPerPx.y;
  budget.gazeCm = glm::vec3(gx, gy, -budget.distanceCm);
  budget.minSamples = settings.minSamples;
  budget.maxSamples = settings.maxSamples;
  budget.displayLimitCpd = displayLimitCpd(display, settings.limitGrid);
  budget.scale = settings.scale;
  budget.tan2Thresholds.fill(-1.0f);
  for (int k = settings.minSamples + 1; k <= settings.maxSamples; ++k) {
    const double thresholdDeg = eccentricityThresholdDeg(k, budget.displayLimitCpd, settings);
    float tan2 = -1.0f;  // never: |c|² >= 0 > -1·d²
    if (thresholdDeg >= 90.0) {
      tan2 = 3.4e38f;  // always (within any display)
    } else if (thresholdDeg >= 0.0) {
      const double t = std::tan(thresholdDeg * std::numbers::pi / 180.0);
      tan2 = static_cast<float>(t * t);
    }
    budget.tan2Thresholds[static_cast<size_t>(k - settings.minSamples - 1)] = tan2;
  }
  return budget;
}

SampleBudget uniformSampleBudget(int samples) {
  SampleBudget budget;
  budget.minSamples = samples;
  budget.maxSamples = samples;
  budget.tan2Thresholds.fill(-1.0f);
  return budget;
}

int sampleCountAt(const SampleBudget& b, int x, int y) {
  // Keep this in step with foveatedSampleCount() in shaders/include/foveation.glsl:
  // the same operations in the same order (it binary-searches the same
  // monotone predicate that this counts).
  if (b.minSamples == b.maxSamples) return b.minSamples;  // uniform: what counting gives too
  const float px = ((static_cast<float>(x) + 0.5f) - b.halfSizePx.x) * b.cmPerPx.x;
  const float py = (b.halfSizePx.y - (static_cast<float>(y) + 0.5f)) * b.cmPerPx.y;
  const float pz = -b.distanceCm;
  const glm::vec3 g = b.gazeCm;
  const float cx = py * g.z - pz * g.y;
  const float cy = pz * g.x - px * g.z;
  const float cz = px * g.y - py * g.x;
  const float cross2 = (cx * cx + cy * cy) + cz * cz;
  const float dot = (px * g.x + py * g.y) + pz * g.z;
  if (dot <= 0.0f) return b.minSamples;  // 90° or more away: periphery
  const float dot2 = dot * dot;
  int count = b.minSamples;
  for (int i = 0; i < b.maxSamples - b.minSamples; ++i)
    if (cross2 <= b.tan2Thresholds[static_cast<size_t>(i)] * dot2) ++count;
  return count;
}

float eccentricityDegAt(const SampleBudget& b, int x, int y) {
  const glm::vec3 a(((static_cast<float>(x) + 0.5f) - b.halfSizePx.x) * b.cmPerPx.x,
                    (b.halfSizePx.y - (static_cast<float>(y) + 0.5f)) * b.cmPerPx.y, -b.distanceCm);
  const float radians = std::atan2(glm::length(glm::cross(a, b.gazeCm)), glm::dot(a, b.gazeCm));
  return radians * (180.0f / std::numbers::pi_v<float>);
}

std::vector<std::uint8_t> sampleCountMap(const SampleBudget& budget, int width, int height) {
  std::vector<std::uint8_t> map(static_cast<size_t>(width) * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      map[static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)] =
          static_cast<std::uint8_t>(sampleCountAt(budget, x, y));
  return map;
}

double meanSampleCount(const SampleBudget& budget, int width, int height) {
  const auto counts = sampleCountMap(budget, width, height);
  double sum = 0.0;
  for (auto n : counts) sum += n;
  return counts.empty() ? 0.0 : sum / static_cast<double>(counts.size());
}

}  // namespace fovea::foveation
