// The display model by hand: sRGB codes decoded with IEC 61966-2-1 and
// scaled between the panel's black and peak.
#include "engine/reference/displayed_luminance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace fovea::reference {
namespace {

double decode(int code) {
  const double v = code / 255.0;
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

TEST(DisplayedLuminance, CodesSpanBlackToPeakThroughTheSrgbCurve) {
  const DisplayModel model;  // 200 cd/m², 0.2 cd/m² black
  EXPECT_DOUBLE_EQ(displayedLuminance({0, 0, 0}, model), 0.2);
  EXPECT_DOUBLE_EQ(displayedLuminance({255, 255, 255}, model), 200.0);
  EXPECT_NEAR(displayedLuminance({128, 128, 128}, model), 0.2 + 199.8 * decode(128), 1e-9);
  EXPECT_NEAR(displayedLuminance({0, 255, 0}, model), 0.2 + 199.8 * 0.7152, 1e-9);
}

TEST(DisplayedLuminance, AoDarkensTheAmbientTermOnlyAsTheLightingPassDoes) {
  LitParts lit;
  lit.size = {2, 1};
  lit.ambient = {glm::vec3(0.5f), glm::vec3(0.5f)};
  lit.direct = {glm::vec3(0.25f), glm::vec3(0.25f)};
  lit.exposure = 1.0;
  const std::vector<float> ao{1.0f, 0.5f};
  auto luminance = displayedFrameLuminance(lit, ao, {});
  ASSERT_TRUE(luminance) << luminance.error().message;
  for (int i = 0; i < 2; ++i) {
    const double hdr = 0.5 * ao[i] + 0.25;  // ambient · AO + direct: 0.75 and 0.5
    // The composite's tone map on grey below its shoulder (0.76): x − 0.04.
    const double mapped = hdr - 0.04;
    const double encoded = 1.055 * std::pow(mapped, 1.0 / 2.4) - 0.055;
    const int code = static_cast<int>(std::lround(encoded * 255.0));
    EXPECT_NEAR((*luminance)[i], 0.2 + 199.8 * decode(code), 1e-4) << i;
  }
  lit.aoOnAllTerms = true;
  luminance = displayedFrameLuminance(lit, ao, {});
  ASSERT_TRUE(luminance);
  const double mapped = 0.75 * 0.5 - 0.04;  // (ambient + direct) · AO, then x − 0.04
  const int code =
      static_cast<int>(std::lround((1.055 * std::pow(mapped, 1.0 / 2.4) - 0.055) * 255.0));
  EXPECT_NEAR((*luminance)[1], 0.2 + 199.8 * decode(code), 1e-4);
}

TEST(DisplayedLuminance, TheAoViewShowsAoAsTheDisplayValue) {
  auto luminance = displayedAoLuminance(std::vector<float>{0.0f, 1.0f, 0.5f}, {});
  ASSERT_TRUE(luminance);
  EXPECT_NEAR((*luminance)[0], 0.2, 1e-6);
  EXPECT_NEAR((*luminance)[1], 200.0, 1e-4);
  EXPECT_NEAR((*luminance)[2], 0.2 + 199.8 * decode(128), 1e-4);
}

TEST(DisplayedLuminance, ANanAoOrAMismatchedSizeIsAClearError) {
  LitParts lit;
  lit.size = {2, 1};
  lit.ambient = lit.direct = {glm::vec3(1.0f), glm::vec3(1.0f)};
  auto bad = displayedFrameLuminance(
      lit, std::vector<float>{1.0f, std::numeric_limits<float>::quiet_NaN()}, {});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("AO value 1 is NaN"), std::string::npos)
      << bad.error().message;
  bad = displayedFrameLuminance(lit, std::vector<float>{1.0f}, {});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("holds 1 values, expected 2"), std::string::npos)
      << bad.error().message;
}

}  // namespace
}  // namespace fovea::reference
