// renderableGazePx: the gaze position the renderer may use (issue 18).
#include "engine/foveation/fovea_gaze.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/foveation/display_geometry.hpp"

namespace fovea::foveation {
namespace {

const DisplayGeometry paper = DisplayGeometry::paper();

TEST(RenderableGaze, NotANumberHasNoPosition) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const glm::dvec2 p :
       {glm::dvec2(nan, 10.0), glm::dvec2(10.0, nan), glm::dvec2(inf, 0.0), glm::dvec2(0.0, -inf)})
    EXPECT_FALSE(renderableGazePx(p, paper.centrePx())) << p.x << ", " << p.y;
}

TEST(RenderableGaze, NearGazesAreKeptAsTheyAre) {
  for (const glm::dvec2 p :
       {glm::dvec2(100.0, 200.0), glm::dvec2(-5000.0, 9000.0), glm::dvec2(640.0 + 0.99e7, 360.0)})
    EXPECT_EQ(renderableGazePx(p, paper.centrePx()), p);
}

TEST(RenderableGaze, FarGazesArePulledInAlongTheirDirection) {
  const glm::dvec2 centre = paper.centrePx();
  struct Case {
    glm::dvec2 gaze, expected;
  };
  const double r = kFarthestGazePx / std::sqrt(2.0);
  for (const Case c :
       {Case{{1e30, 360.0}, {640.0 + 1e7, 360.0}}, Case{{-1e30, -1e30}, {640.0 - r, 360.0 - r}},
        Case{{1e300, -1e300}, {640.0 + r, 360.0 - r}}, Case{{640.0, 2e7}, {640.0, 360.0 + 1e7}}}) {
    const auto got = renderableGazePx(c.gaze, centre);
    ASSERT_TRUE(got);
    EXPECT_NEAR(got->x, c.expected.x, 1e-6 * kFarthestGazePx) << c.gaze.x << ", " << c.gaze.y;
    EXPECT_NEAR(got->y, c.expected.y, 1e-6 * kFarthestGazePx) << c.gaze.x << ", " << c.gaze.y;
  }
  // On the paper's display the pulled-in gaze is within 0.01 deg of the one
  // at infinity: seen from the screen centre, a gaze far to the right is 90 deg off.
  const auto right = renderableGazePx({1e30, 360.0}, centre);
  EXPECT_NEAR(paper.eccentricityDeg(centre, *right), 90.0, 0.01);
}

TEST(DisplayGeometry, CheckNamesTheSourceAndTheField) {
  DisplayGeometry display = paper;
  EXPECT_TRUE(display.check("GD-SSAO display"));
  display.heightCm = 0.0;
  auto refused = display.check("GD-SSAO display");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message,
            "GD-SSAO display: height must be a positive number of cm, found 0");
}

}  // namespace
}  // namespace fovea::foveation
