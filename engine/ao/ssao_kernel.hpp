#pragma once
// The SSAO sample kernel and the 4 × 4 rotation noise, shared by the GPU pass
// (uploaded as uniform arrays) and the CPU reference, so both use the same
// float values. docs/ssao.md explains the choices.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::ao {

inline constexpr int maxSsaoKernelSize = 64;
// Lowest sample elevation above the tangent plane, as the z of a unit
// direction (≈ 8.6°): samples lying almost in the plane only measure depth
// quantisation, not occlusion.
inline constexpr double ssaoMinElevationZ = 0.15;
// Sample lengths run from this fraction of the radius up to 1.
inline constexpr double ssaoMinSampleLength = 0.1;

// The i-th number of the van der Corput sequence in `base` (digits of i mirrored
// about the radix point): 0, 1/2, 1/4, 3/4, ... for base 2.
double radicalInverse(unsigned index, unsigned base);

// Sample i of the kernel, in the tangent frame (z along the normal, |s| ≤ 1).
// It depends only on i, never on the kernel size: a kernel of size K is the
// first K samples of the size-64 kernel, and every prefix is a Halton set
// (bases 2, 3, 5 for azimuth, elevation and length), so the first n samples
// are well spread for every n. Directions are cosine-weighted with elevation
// z ≥ ssaoMinElevationZ; lengths are 0.1 + 0.9 u² (denser near the centre).
glm::vec3 ssaoKernelSample(int index);
// Fails unless 1 ≤ size ≤ maxSsaoKernelSize.
core::Result<std::vector<glm::vec3>> ssaoKernel(int size);

// The 4 × 4 tile of rotations about the normal, (cos θ, sin θ) for pixel
// (x mod 4, y mod 4) at index (y mod 4) · 4 + (x mod 4), y counted from the
// bottom row as GL does. θ = 2π (bayer(x, y) + 0.5) / 16 with the 4 × 4 Bayer
// matrix: the tile holds 16 evenly spaced rotations, and neighbours differ
// by large angles, so a 4 × 4 box average sees every rotation exactly once.
using SsaoNoise = std::array<glm::vec2, 16>;
SsaoNoise ssaoRotationNoise();
// The 4 × 4 Bayer matrix's entry (0 … 15) for pixel (x mod 4, y mod 4), y
// from the bottom row: any 4 × 4 window holds each entry once.
int bayer4(int x, int y);

}  // namespace fovea::ao
