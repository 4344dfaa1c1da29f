// DisplayGeometry against values worked out by hand (right triangles on the
// paper's 51 x 28.5 cm screen at 65 cm; see the comment beside each number).
#include "engine/foveation/display_geometry.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

namespace fovea::foveation {
namespace {

const DisplayGeometry paperDisplay = DisplayGeometry::paper();

TEST(DisplayGeometry, PaperPreset) {
  EXPECT_EQ(paperDisplay.widthCm, 51.0);
  EXPECT_EQ(paperDisplay.heightCm, 28.5);
  EXPECT_EQ(paperDisplay.viewingDistanceCm, 65.0);
  EXPECT_EQ(paperDisplay.nativePx, glm::ivec2(1920, 1080));
  EXPECT_EQ(paperDisplay.renderPx, glm::ivec2(1280, 720));
}

TEST(DisplayGeometry, PixelToEyeSpace) {
  // Centre of the picture: on the axis, 65 cm in front (-Z).
  const glm::dvec3 centre = paperDisplay.eyeSpacePointCm({640, 360});
  EXPECT_DOUBLE_EQ(centre.x, 0.0);
  EXPECT_DOUBLE_EQ(centre.y, 0.0);
  EXPECT_DOUBLE_EQ(centre.z, -65.0);
  // Top-left corner: half the width left, half the height up.
  const glm::dvec3 topLeft = paperDisplay.eyeSpacePointCm({0, 0});
  EXPECT_DOUBLE_EQ(topLeft.x, -25.5);
  EXPECT_DOUBLE_EQ(topLeft.y, 14.25);
  // Bottom-right pixel centre: 0.5 px = 51/2560 cm in from the right edge.
  const glm::dvec3 lastPixel = paperDisplay.eyeSpacePointCm({1279.5, 719.5});
  EXPECT_NEAR(lastPixel.x, 25.5 - 51.0 / 2560.0, 1e-12);
  EXPECT_NEAR(lastPixel.y, -14.25 + 28.5 / 1440.0, 1e-12);
}

TEST(DisplayGeometry, EccentricityHandValues) {
  // atan(25.5 / 65) = 21.420459 deg: centre to the middle of the right edge.
  EXPECT_NEAR(paperDisplay.eccentricityDeg({1280, 360}, {640, 360}), 21.420459119, 1e-8);
  // atan(hypot(25.5, 14.25) / 65) = 24.199527 deg: centre to a corner.
  EXPECT_NEAR(paperDisplay.eccentricityDeg({0, 0}, {640, 360}), 24.199526887, 1e-8);
  // Corner to opposite corner, law of cosines on the two 70.33 cm rays: 48.399054 deg
  // (not twice the corner value's complement; the rays are symmetric about the axis).
  EXPECT_NEAR(paperDisplay.eccentricityDeg({0, 0}, {1280, 720}), 48.399053774, 1e-8);
}

TEST(DisplayGeometry, EccentricityIsZeroOnGazeAndSymmetric) {
  EXPECT_EQ(paperDisplay.eccentricityDeg({100.5, 200.5}, {100.5, 200.5}), 0.0);
  // A tiny offset stays resolvable (acos would return 0 here): 1e-6 px at the
  // centre is 1e-6 * 51/1280 cm at 65 cm = 3.512e-8 deg.
  const double tiny = paperDisplay.eccentricityDeg({640 + 1e-6, 360}, {640, 360});
  EXPECT_NEAR(tiny, 1e-6 * 51.0 / 1280.0 / 65.0 * 180.0 / std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(paperDisplay.eccentricityDeg({10, 700}, {900, 20}),
                   paperDisplay.eccentricityDeg({900, 20}, {10, 700}));
}

TEST(DisplayGeometry, DegreesPerPixel) {
  // At the centre one render pixel is 51/1280 cm wide: 2 atan(0.0199219/65) = 0.0351212 deg.
  EXPECT_NEAR(paperDisplay.degreesPerPixelX({640, 360}), 0.035121209900, 1e-10);
  // ... and 28.5/720 cm tall: 0.0348917 deg.
  EXPECT_NEAR(paperDisplay.degreesPerPixelY({640, 360}), 0.034891659523, 1e-10);
  // A native pixel is 51/1920 cm: 0.0234141 deg; 28.5/1080 cm: 0.0232611 deg.
  EXPECT_NEAR(paperDisplay.degreesPerPixelX({640, 360}, PixelGrid::native), 0.023414140341, 1e-10);
  EXPECT_NEAR(paperDisplay.degreesPerPixelY({640, 360}, PixelGrid::native), 0.023261106748, 1e-10);
  // At the left edge the pixel is seen obliquely: atan(25.5/65) - atan((25.5-w)/65) = 0.0304432.
  EXPECT_NEAR(paperDisplay.degreesPerPixelX({0.5, 360}), 0.030443163579, 1e-10);
  // Pixels per degree: the inverse of the mean span, 2 / (0.0351212 + 0.0348917) = 28.566.
  EXPECT_NEAR(paperDisplay.pixelsPerDegree({640, 360}), 2.0 / (0.0351212099 + 0.0348916595), 1e-6);
}

TEST(DisplayGeometry, MakeRejectsBadValues) {
  auto zero = DisplayGeometry::make(0, 28.5, 65, {1920, 1080}, {1280, 720}, "test.json");
  ASSERT_FALSE(zero);
  EXPECT_EQ(zero.error().message, "test.json: width must be a positive number of cm, found 0");
  auto nan = DisplayGeometry::make(51, 28.5, std::numeric_limits<double>::quiet_NaN(), {1920, 1080},
                                   {1280, 720});
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().message.find("viewing distance"), std::string::npos);
  auto noPixels = DisplayGeometry::make(51, 28.5, 65, {1920, 1080}, {0, 720});
  ASSERT_FALSE(noPixels);
  EXPECT_NE(noPixels.error().message.find("render resolution"), std::string::npos);
}

TEST(DisplayGeometry, Parse) {
  auto paper = DisplayGeometry::parse("paper", {640, 360});
  ASSERT_TRUE(paper);
  EXPECT_EQ(paper->renderPx, glm::ivec2(640, 360));
  EXPECT_EQ(paper->nativePx, glm::ivec2(1920, 1080));
  auto custom = DisplayGeometry::parse("60,34,80", {1920, 1080});
  ASSERT_TRUE(custom);
  EXPECT_EQ(custom->widthCm, 60.0);
  EXPECT_EQ(custom->heightCm, 34.0);
  EXPECT_EQ(custom->viewingDistanceCm, 80.0);
  for (const char* bad : {"", "60,34", "60,,80", "60,34,80,1", "a,b,c", "60,34,80cm"}) {
    auto parsed = DisplayGeometry::parse(bad, {1280, 720});
    ASSERT_FALSE(parsed) << bad;
    EXPECT_NE(parsed.error().message.find("expected \"paper\" or W_CM,H_CM,D_CM"),
              std::string::npos);
  }
  auto negative = DisplayGeometry::parse("60,-34,80", {1280, 720});
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().message.find("height"), std::string::npos);
}

}  // namespace
}  // namespace fovea::foveation
