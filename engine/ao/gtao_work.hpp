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

struct GtaoWork {
  int slices = 1;
  int stepsPerSide = 1;
  // Depth fetches per pixel: a step on each side of each slice.
  int taps() const { return 2 * slices * stepsPerSide; }
};

// N samples (clamped to [1, gtaoMaxSamples]) as slices × steps: slices =
// ⌈N/32⌉, steps per side = max(1, round(N / 4·slices)), so taps ≈ N/2
// (equal for N = 4m ≤ 32 and at 40, 48, 56, 64; 2 at the least) and the work
// follows the budget as SSAO's one fetch per sample does. Half a tap per
// sample because a GTAO tap (a fetch, the eye ray's tangent-plane meeting,
// the slab) cost 1.3–1.4 SSAO samples on llvmpipe (tests/bench/ao_cost),
// and one slice of eight steps per side (16 taps) erred by 0.063 and 0.112
// against ray-traced AO where two slices of eight erred by 0.061 and 0.107
// and two of four by 0.068 and 0.114 (cathedral, dragon box; 640 × 360,
// tests/bench/ao_error): steps matter more than slices once the blur's
// 4 × 4 window holds 16 slice directions.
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
