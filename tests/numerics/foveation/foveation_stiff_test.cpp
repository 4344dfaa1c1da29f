// Stiff and extreme cases of the foveation model (issue 5): tiny and huge
// displays, distances and scales, gazes on a pixel centre, on the border,
// far off-screen and not finite, eccentricities up to 89.9°.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "engine/foveation/gd_csf.hpp"
#include "engine/foveation/sample_budget.hpp"

namespace fovea::foveation {
namespace {

DisplayGeometry display(double w, double h, double d, glm::ivec2 px) {
  auto made = DisplayGeometry::make(w, h, d, px, px);
  EXPECT_TRUE(made) << made.error().message;
  return *made;
}

FoveationSettings settingsOf(int nMin, int nMax, double s) {
  FoveationSettings f;
  f.minSamples = nMin;
  f.maxSamples = nMax;
  f.scale = s;
  return f;
}

struct Geometry {
  const char* name;
  DisplayGeometry display;
};

std::vector<Geometry> geometries() {
  return {{"paper", DisplayGeometry::paper()},
          {"1 cm away", display(51.0, 28.5, 1.0, {1280, 720})},
          {"10 m away", display(51.0, 28.5, 1000.0, {1280, 720})},
          {"1x1 px", display(10.0, 10.0, 50.0, {1, 1})},
          {"8K", display(120.0, 67.5, 100.0, {7680, 4320})},
          {"89.9 deg wide",
           display(2.0 * 1.0 * std::tan(89.9 * std::numbers::pi / 180.0), 1.0, 1.0, {1000, 2})}};
}

// Pixels to probe: corners, centre, the gaze's pixel and a grid, capped so
// the 8K case stays quick.
std::vector<glm::ivec2> probes(glm::ivec2 size, glm::dvec2 gaze) {
  std::vector<glm::ivec2> p = {{0, 0}, {size.x - 1, 0}, {0, size.y - 1}, size - 1, size / 2};
  const glm::ivec2 g = glm::clamp(glm::ivec2(glm::floor(gaze)), glm::ivec2(0), size - 1);
  p.push_back(g);
  const int steps = 40;
  for (int j = 0; j <= steps; ++j)
    for (int i = 0; i <= steps; ++i)
      p.push_back({(size.x - 1) * i / steps, (size.y - 1) * j / steps});
  return p;
}

TEST(FoveationStiff, CountsAreIntegersInRangeEverywhere) {
  for (const auto& [name, d] : geometries()) {
    const glm::dvec2 size(d.renderPx);
    for (const glm::dvec2 gaze : {size * 0.5, glm::dvec2(0.5, 0.5), glm::dvec2(0.0, size.y * 0.5),
                                  glm::dvec2(1e6, -1e6), glm::dvec2(-1e6, 1e6)}) {
      for (const auto& settings : {settingsOf(2, 32, 1.0), settingsOf(2, 32, 100.0),
                                   settingsOf(8, 8, 1.0), settingsOf(1, 64, 1.0)}) {
        const SampleBudget budget = makeSampleBudget(d, gaze, settings);
        for (float t : budget.tan2Thresholds) ASSERT_FALSE(std::isnan(t)) << name;
        for (const glm::ivec2 p : probes(d.renderPx, gaze)) {
          const int n = sampleCountAt(budget, p.x, p.y);
          ASSERT_GE(n, settings.minSamples) << name;
          ASSERT_LE(n, settings.maxSamples) << name;
          ASSERT_FALSE(std::isnan(eccentricityDegAt(budget, p.x, p.y))) << name;
        }
      }
    }
  }
}

TEST(FoveationStiff, GazeOnAPixelCentreIsZeroEccentricityAndFullSamples) {
  const DisplayGeometry d = DisplayGeometry::paper();
  const SampleBudget budget = makeSampleBudget(d, {640.5, 360.5}, {});
  EXPECT_EQ(eccentricityDegAt(budget, 640, 360), 0.0f);
  EXPECT_EQ(d.eccentricityDeg({640.5, 360.5}, {640.5, 360.5}), 0.0);
  EXPECT_EQ(sampleCountAt(budget, 640, 360), 32);
}

TEST(FoveationStiff, NonFiniteGazeNeverGivesNaNCounts) {
  const DisplayGeometry d = DisplayGeometry::paper();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const glm::dvec2 gaze :
       {glm::dvec2(nan, 0.0), glm::dvec2(0.0, inf), glm::dvec2(-inf, inf)}) {
    const SampleBudget budget = makeSampleBudget(d, gaze, {});
    for (const glm::ivec2 p : {glm::ivec2(0, 0), glm::ivec2(640, 360)}) {
      const int n = sampleCountAt(budget, p.x, p.y);
      EXPECT_GE(n, 2);
      EXPECT_LE(n, 32);
    }
  }
  // (The GD-SSAO node treats such a gaze as invalid and renders full quality;
  // tests/gpu/passes_gdssao checks that.)
}

TEST(FoveationStiff, CountsNeverIncreaseWithEccentricity) {
  for (const auto& [name, d] : geometries()) {
    if (d.renderPx.x < 8) continue;
    const glm::dvec2 gaze = glm::dvec2(d.renderPx) * glm::dvec2(0.3, 0.4);
    const SampleBudget budget = makeSampleBudget(d, gaze, {});
    // Along rays from the gaze pixel outwards, in 8 directions.
    const glm::ivec2 g(gaze);
    for (const glm::ivec2 step :
         {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1),
          glm::ivec2(1, 1), glm::ivec2(-1, -1), glm::ivec2(1, -1), glm::ivec2(-1, 1)}) {
      int previous = 1000;
      float previousE = -1.0f;
      for (glm::ivec2 p = g; p.x >= 0 && p.y >= 0 && p.x < d.renderPx.x && p.y < d.renderPx.y;
           p += step) {
        const int n = sampleCountAt(budget, p.x, p.y);
        const float e = eccentricityDegAt(budget, p.x, p.y);
        if (e > previousE) {
          ASSERT_LE(n, previous) << name << " at (" << p.x << ", " << p.y << ")";
        }
        previous = n;
        previousE = e;
      }
    }
  }
}

TEST(FoveationStiff, SinglePrecisionEccentricityIsWithin1e4DegAndSymmetric) {
  double worst = 0.0, worstAsymmetry = 0.0;
  for (const auto& [name, d] : geometries()) {
    const glm::dvec2 gaze = glm::dvec2(d.renderPx) * 0.5;  // symmetric probes need a centred gaze
    const SampleBudget budget = makeSampleBudget(d, gaze, {});
    for (const glm::ivec2 p : probes(d.renderPx, gaze)) {
      const double reference = d.eccentricityDeg({p.x + 0.5, p.y + 0.5}, gaze);
      const double single = eccentricityDegAt(budget, p.x, p.y);
      worst = std::max(worst, std::abs(single - reference));
      // The mirror image of p about the screen centre (= the gaze).
      const glm::ivec2 mirror = d.renderPx - 1 - p;
      worstAsymmetry = std::max(worstAsymmetry,
                                std::abs(single - eccentricityDegAt(budget, mirror.x, mirror.y)));
      ASSERT_LT(std::abs(single - reference), 1e-4) << name << " at (" << p.x << ", " << p.y << ")";
    }
  }
  std::printf("single vs double eccentricity: worst %.2e deg; worst asymmetry %.2e deg\n", worst,
              worstAsymmetry);
  EXPECT_LT(worstAsymmetry, 1e-4);
}

TEST(FoveationStiff, BadSettingsAreClearErrors) {
  EXPECT_FALSE(settingsOf(33, 32, 1.0).validate("x"));
  EXPECT_FALSE(settingsOf(2, 32, 0.99).validate("x"));
  EXPECT_FALSE(settingsOf(2, 32, std::numeric_limits<double>::infinity()).validate("x"));
  EXPECT_FALSE(DisplayGeometry::make(0.0, 28.5, 65.0, {1280, 720}, {1280, 720}));
  EXPECT_FALSE(DisplayGeometry::make(51.0, 28.5, -1.0, {1280, 720}, {1280, 720}));
}

}  // namespace
}  // namespace fovea::foveation
