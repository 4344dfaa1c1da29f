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
// Steps per side of a slice once N ≥ 16; fewer samples drop steps first.
inline constexpr int gtaoFullStepsPerSide = 8;

struct GtaoWork {
  int slices = 1;
  int stepsPerSide = 1;
  // Depth fetches per pixel: a step on each side of each slice.
  int taps() const { return 2 * slices * stepsPerSide; }
};

// N samples (clamped to [1, gtaoMaxSamples]) as slices × steps: slices =
// ⌈N/16⌉, steps per side = max(1, round(N / 2·slices)), so taps ≈ N (equal
// at every even N ≤ 16 and at 24, 32, 48, 64) and the work follows the
// budget as SSAO's one fetch per sample does. Two slices of eight steps at
// N = 32 rather than four of four: the per-slice set-up (the projected
// normal, three acos) cost 23 % of the pass on llvmpipe (tests/bench/ao_cost),
// and the blur's 4 × 4 window still sees 32 slice directions.
GtaoWork gtaoWork(int samples);

// Per-pixel noise in [0, 1), exact in float and double (24-bit fixed point
// from 32-bit integer arithmetic). Stratified in every 4 × 4 window, so the
// bilateral blur's 4 × 4 window averages one value from each sixteenth: the
// Bayer entry of (x mod 4, y mod 4) picks the stratum, and the R2 sequence's
// dither (Roberts 2018: fract(α₁·bx + α₂·by), α = 1/g, 1/g², g the plastic
// number) of the 4 × 4 block (bx, by) the offset inside it, so the pattern
// never repeats; the frame index shifts it by the golden ratio. Deterministic
// per frame index. `pixel` counts rows from the bottom, as GL does.
double gtaoSliceNoise(glm::ivec2 pixel, std::uint32_t frame);
// The same with the Bayer matrix and the dither transposed, for the step
// offsets.
double gtaoStepNoise(glm::ivec2 pixel, std::uint32_t frame);

}  // namespace fovea::ao
