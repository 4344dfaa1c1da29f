#pragma once
// The per-pixel sample budget N(E) as the GPU computes it, reproduced bit for
// bit on the CPU. Eccentricity thresholds (E_k, from gd_csf.hpp) are
// precomputed once a frame; per pixel, only float additions and
// multiplications in a fixed order decide the count:
//
//   a = eye->pixel, g = eye->gaze (cm, float), c = a × g, d = a · g
//   N = Nmin + #{k : |c|² <= tan²(E_k)·d²}          (E <= E_k)
//
// No atan2, acos or sqrt per pixel, and `precise` in GLSL (no fused
// multiply-add), so shaders/include/foveation.glsl and sampleCountAt() give
// equal integers at every pixel. The C++ side is compiled with
// -ffp-contract=off for the same reason. The GPU finds the count by binary
// search, the CPU by counting: the same integer, since the thresholds fall
// with k and multiplying by d² > 0 keeps their order in float.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/gd_csf.hpp"

namespace fovea::foveation {

// One threshold for each count above Nmin: at most Nmax's bound.
inline constexpr int kMaxThresholds = kMaxSamples;

// What the shader's foveation uniforms hold for one frame.
struct SampleBudget {
  glm::vec2 cmPerPx{0.0f};     // physical size of a render pixel
  glm::vec2 halfSizePx{0.0f};  // half the render resolution
  float distanceCm = 0.0f;
  glm::vec3 gazeCm{0.0f};  // eye->gaze point on the screen plane
  int minSamples = 2;
  int maxSamples = 32;
  // tan²(E_k) for k = Nmin+1 .. Nmax (index k - Nmin - 1); -1 when N >= k
  // is never reached.
  std::array<float, kMaxThresholds> tan2Thresholds{};
  double displayLimitCpd = 0.0;
  double scale = 1.0;  // s, for the region-of-interest view n(E)
};

// gazePx: render pixels, origin top-left, may lie off the screen.
SampleBudget makeSampleBudget(const DisplayGeometry& display, glm::dvec2 gazePx,
                              const FoveationSettings& settings);

// Every pixel `samples` (full-frame SSAO): the budget that makes the one
// SSAO program run uniformly.
SampleBudget uniformSampleBudget(int samples);

// The count for pixel (x, y), origin top-left: equal to the GPU's.
int sampleCountAt(const SampleBudget& budget, int x, int y);
// The pixel's eccentricity in single precision, as the GPU's ROI view
// computes it (atan2 of the same cross and dot products).
float eccentricityDegAt(const SampleBudget& budget, int x, int y);

std::vector<std::uint8_t> sampleCountMap(const SampleBudget& budget, int width, int height);
// Mean N over a width x height frame (0 for an empty one).
double meanSampleCount(const SampleBudget& budget, int width, int height);

}  // namespace fovea::foveation
