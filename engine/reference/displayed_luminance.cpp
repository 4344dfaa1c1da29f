#include "engine/reference/displayed_luminance.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/reference/composite.hpp"
#include "engine/reference/lighting.hpp"

namespace fovea::reference {
namespace {

// Linear value of each 8-bit sRGB code, decoded once.
const std::array<double, 256>& decodedCodes() {
  static const std::array<double, 256> table = [] {
    std::array<double, 256> t{};
    for (int v = 0; v < 256; ++v) t[v] = srgbByteToLinear(static_cast<std::uint8_t>(v));
    return t;
  }();
  return table;
}

core::Result<void> checkAo(std::span<const float> ao, std::size_t expected) {
  if (ao.size() != expected)
    return core::fail("displayed luminance: the AO image holds ", ao.size(), " values, expected ",
                      expected);
  for (std::size_t i = 0; i < ao.size(); ++i)
    if (std::isnan(ao[i]))
      return core::fail("displayed luminance: AO value ", i,
                        " is NaN (expected a number in [0, 1])");
  return {};
}

}  // namespace

double displayedLuminance(const glm::u8vec3& code, const DisplayModel& model) {
  const auto& linear = decodedCodes();
  // Rec. 709 / sRGB primaries' luminance weights.
  const double y = 0.2126 * linear[code.x] + 0.7152 * linear[code.y] + 0.0722 * linear[code.z];
  return model.blackCdM2 + (model.peakCdM2 - model.blackCdM2) * y;
}

core::Result<std::vector<float>> displayedFrameLuminance(const LitParts& lit,
                                                         std::span<const float> ao,
                                                         const DisplayModel& model) {
  const auto pixels = static_cast<std::size_t>(lit.size.x) * static_cast<std::size_t>(lit.size.y);
  if (lit.ambient.size() != pixels || lit.direct.size() != pixels)
    return core::fail("displayed luminance: the lit parts hold ", lit.ambient.size(), " and ",
                      lit.direct.size(), " pixels, expected ", pixels);
  if (auto ok = checkAo(ao, pixels); !ok) return std::unexpected(ok.error());
  std::vector<float> out(pixels);
  for (std::size_t i = 0; i < pixels; ++i) {
    const double a = appliedAo(ao[i], lit.aoIntensity);
    const glm::dvec3 ambient(lit.ambient[i]), direct(lit.direct[i]);
    const glm::dvec3 hdr = lit.aoOnAllTerms ? (ambient + direct) * a : ambient * a + direct;
    const glm::dvec3 encoded = compositeFinal(hdr, lit.exposure);
    out[i] = static_cast<float>(
        displayedLuminance({toUnorm8(encoded.x), toUnorm8(encoded.y), toUnorm8(encoded.z)}, model));
  }
  return out;
}

core::Result<std::vector<float>> displayedAoLuminance(std::span<const float> ao,
                                                      const DisplayModel& model) {
  if (auto ok = checkAo(ao, ao.size()); !ok) return std::unexpected(ok.error());
  std::vector<float> out(ao.size());
  for (std::size_t i = 0; i < ao.size(); ++i) {
    const std::uint8_t code = toUnorm8(compositeAo(ao[i]));
    out[i] = static_cast<float>(displayedLuminance({code, code, code}, model));
  }
  return out;
}

}  // namespace fovea::reference
