#pragma once
// CPU reference of the composite pass (engine/passes/composite.hpp),
// written separately from shaders/composite.frag: each view's encoding of one
// pixel into display values in [0, 1], and the 8-bit rounding GL applies.
#include <cstdint>

#include <glm/glm.hpp>

namespace fovea::reference {

// 1 − exp(−exposure · x) per channel; negative and NaN input give 0.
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
