#pragma once
// CPU reference of the composite pass (engine/passes/composite.hpp),
// written separately from shaders/composite.frag: each view's encoding of one
// pixel into display values in [0, 1], and the 8-bit rounding GL applies.
#include <cstdint>

#include <glm/glm.hpp>

namespace fovea::reference {

// The Khronos PBR Neutral tone map of exposure · hdr: the identity less a
// black offset (x − 6.25x² below 0.08, else 0.04) while the peak channel
// stays under 0.76, then the peak compressed to 1 − 0.24²/(peak − 0.52) and
// the colour desaturated towards it. NaN and negative input give 0.
glm::dvec3 referenceToneMap(const glm::dvec3& hdr, double exposure);
// IEC 61966-2-1 encoding, input clamped to [0, 1].
double referenceLinearToSrgb(double linear);

glm::dvec3 compositeFinal(const glm::dvec3& hdr, double exposure);
double compositeAo(double ao);
glm::dvec3 compositeNormal(const glm::vec2& octahedral);
double compositeDepth(double depth, double nearM, double depthScaleM);
glm::dvec3 compositeAlbedo(const glm::dvec3& linearAlbedo);

// How a [0, 1] value lands in an RGBA8 target (round to nearest).
std::uint8_t toUnorm8(double value);

}  // namespace fovea::reference
