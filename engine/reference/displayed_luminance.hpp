#pragma once
// What the viewer's panel emits, in cd/m², for the JND metric (jnd.hpp,
// docs/metrics.md "What the viewer sees"). The display model decides what
// one JND means, so it is stated, not implied:
//
//   code  = round(255 · sRGB(toneMapped))    the RGBA8 target (composite.hpp)
//   L     = black + (peak − black) · Y(sRGB⁻¹(code / 255))
//
// with Y the Rec. 709 luminance of the decoded linear RGB. The default is a
// 200 cd/m² LCD with a 1000:1 contrast ratio in a darkened room (the paper's
// apparatus, Sect. 4.4, gives no luminance; 200 cd/m² is a typical office
// LCD's peak).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::reference {

struct DisplayModel {
  double peakCdM2 = 200.0;
  double blackCdM2 = 0.2;
};

// One pixel's luminance for a displayed 8-bit sRGB code value per channel.
double displayedLuminance(const glm::u8vec3& code, const DisplayModel& model);

// The lit frame in the two parts AO acts on (passes/lighting.hpp's model:
// lit = ambient · AO^k + direct, or (ambient + direct) · AO^k with AO on
// all terms, k the AO intensity), linear HDR RGB, top row first, so any AO image can be applied to
// it on the CPU exactly as the lighting and composite passes do.
struct LitParts {
  glm::ivec2 size{0};
  std::vector<glm::vec3> ambient;  // ambient · albedo
  std::vector<glm::vec3> direct;   // every light's diffuse and specular terms
  bool aoOnAllTerms = false;
  double aoIntensity = 1.0;  // k, GdSsaoSettings::intensity (reference::appliedAo)
  double exposure = 1.0;     // the composite's (CompositeSettings::exposure)
};

// The final view's luminance with `ao` applied (top row first, one value per
// pixel, clamped to [0, 1] and raised to the intensity as the lighting
// pass does, reference::appliedAo), through the
// composite's tone map and sRGB encoding (reference/composite.hpp) and the
// panel. Fails on a size mismatch or a NaN in `ao`.
core::Result<std::vector<float>> displayedFrameLuminance(const LitParts& lit,
                                                         std::span<const float> ao,
                                                         const DisplayModel& model);

// AO alone as the composite's AO view shows it: the value written as the
// display code on all three channels.
core::Result<std::vector<float>> displayedAoLuminance(std::span<const float> ao,
                                                      const DisplayModel& model);

}  // namespace fovea::reference
