#pragma once
// The horizon-based AO pass (engine/passes/gtao.hpp) in plain C++ and double
// precision, for tests: the same slices, steps, noise (ao::gtaoWork,
// ao::gtaoSliceNoise/gtaoStepNoise), falloff and thickness rule, written from
// the GTAO integral, not from the shader. The slice's visibility
// ∫ cos(θ − γ)|sin θ| dθ between the horizons is integrated numerically here
// (the shader uses its closed form), so the two check each other.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

struct GtaoReferenceSettings {
  double radiusM = 0.5;
  double falloffFraction = 0.2;
  double thicknessBlend = 0.0;
  double thicknessM = 0.25;  // GtaoSettings::thicknessM
  int sampleCount = 32;      // used where perPixelSampleCount is empty
  // Optional: a budget per pixel (GL row order), e.g. GD-SSAO's N(E).
  std::span<const int> perPixelSampleCount;
  std::uint32_t frameIndex = 0;
  // For convergence checks (the analytic corner): when > 0, every pixel
  // searches this many slices and steps per side instead of gtaoWork(N),
  // and `jitter` false puts slices and steps at their strata's centres.
  int slices = 0, stepsPerSide = 0;
  bool jitter = true;
};

// AO per pixel in [0, 1] (1 = unoccluded), GL row order. Errors on a
// malformed G-buffer, projection or settings.
core::Result<std::vector<double>> gtaoReference(const GBufferView& gbuffer,
                                                const glm::mat4& projection,
                                                const GtaoReferenceSettings& settings);

// The slice's cosine-weighted visible measure ∫_{θ₋}^{θ₊} cos(θ − γ)|sin θ| dθ
// for θ₋ ≤ 0 ≤ θ₊, by Gauss–Legendre quadrature on each side of θ = 0, as
// gtaoReference integrates it (exposed so that tests can hold it to the
// closed form).
// GTAO at chosen pixels (GL rows), each with the noise of another position:
// what a rate grid computes (passes/gtao.hpp, addGtaoPassAtRate: the sample
// at grid position s stands for a render pixel and takes s's noise).
struct GtaoSampleAt {
  glm::ivec2 pixel{0};
  glm::ivec2 noisePixel{0};
};
core::Result<std::vector<double>> gtaoReferenceAt(const GBufferView& gbuffer,
                                                  const glm::mat4& projection,
                                                  const GtaoReferenceSettings& settings,
                                                  std::span<const GtaoSampleAt> samples);

double gtaoSliceVisibility(double thetaMinus, double thetaPlus, double gamma);

}  // namespace fovea::reference
