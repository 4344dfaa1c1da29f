#pragma once
// What the horizon-based estimator (engine/passes/gtao.hpp, shaders/gtao.frag)
// does with a pixel's sample budget N, and its per-pixel noise: shared by the
// GPU pass (GLSL twin in shaders/include/gtao_work.glsl) and the CPU reference
// (engine/reference/gtao_reference.hpp), so both search the same slices and
// steps. docs/ssao.md "Horizon-based AO" explains the choices.
#include <cstdint>

#include <glm/glm.hpp>

namespace fovea::ao {

// The largest budget the estimator maps (full-frame GTAO at 64 samples).
inline constexpr int gtaoMaxSamples = 64;
// Steps per side of a slice once N ≥ 8; fewer samples drop slices first.
inline constexpr int gtaoFullStepsPerSide = 4;

struct GtaoWork {
  int slices = 1;
  int stepsPerSide = 1;
  // Depth fetches per pixel: a step on each side of each slice.
  int taps() const { return 2 * slices * stepsPerSide; }
};

// N samples (clamped to [1, gtaoMaxSamples]) as slices × steps: slices =
// ⌈N/8⌉, steps per side = max(1, round(N / 2·slices)), so taps ≈ N (equal
// at N = 2, 4, 6, 8, 12, 16, 24, 32, 64) and the work follows the budget as
// SSAO's one fetch per sample does.
GtaoWork gtaoWork(int samples);

// Per-pixel noise in [0, 1), exact in float and double (24-bit fixed point
// from 32-bit integer arithmetic): the R2 sequence's dither (Roberts 2018,
// α = 1/g, 1/g², g the plastic number) over the pixel grid, shifted by the
// golden ratio per frame. It does not repeat with any small period (unlike
// a 4 × 4 tile) and stays deterministic per frame index. `pixel` counts rows
// from the bottom, as GL does.
double gtaoSliceNoise(glm::ivec2 pixel, std::uint32_t frame);
// The same dither with α transposed, for the step offsets.
double gtaoStepNoise(glm::ivec2 pixel, std::uint32_t frame);

}  // namespace fovea::ao
