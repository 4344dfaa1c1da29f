// The user's AO choice (engine/ao/ao_choice.hpp): the estimator's names, the
// radius and intensity checks every path shares, and their messages.
#include "engine/ao/ao_choice.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace fovea::ao {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(AoChoice, EstimatorNamesRoundTripAndCycle) {
  for (AoEstimator e : {AoEstimator::hemisphere, AoEstimator::gtao}) {
    EXPECT_EQ(parseAoEstimator(aoEstimatorName(e)), e);
    EXPECT_EQ(readAoEstimator(aoEstimatorName(e)).value(), e);
  }
  EXPECT_FALSE(parseAoEstimator("GTAO"));
  EXPECT_FALSE(parseAoEstimator(""));
  EXPECT_EQ(aoEstimatorNames(), "hemisphere or gtao");
  EXPECT_EQ(aoEstimatorNames("|", "|"), "hemisphere|gtao");
  EXPECT_EQ(readAoEstimator("hbao").error().message, "expected hemisphere or gtao, found \"hbao\"");
  EXPECT_EQ(nextAoEstimator(AoEstimator::hemisphere), AoEstimator::gtao);
  EXPECT_EQ(nextAoEstimator(AoEstimator::gtao), AoEstimator::hemisphere);
  // Until the measurement decides (issue 15), the paper's estimator.
  EXPECT_EQ(defaultAoEstimator, AoEstimator::gtao);
}

TEST(AoChoice, RadiusIsPositiveAndFinite) {
  EXPECT_EQ(checkAoRadiusM(0.5).value(), 0.5f);
  EXPECT_EQ(checkAoRadiusM(100.0).value(), 100.0f);
  EXPECT_EQ(checkAoRadiusM(0.001).value(), 0.001f);
  for (double bad : {0.0, -0.5, kNaN, kInf, -kInf, 1e300, 1e-300}) {
    auto checked = checkAoRadiusM(bad);
    ASSERT_FALSE(checked) << bad;
    EXPECT_NE(checked.error().message.find("expected a positive finite radius in metres, found "),
              std::string::npos);
  }
  EXPECT_EQ(checkAoRadiusM(-1).error().message,
            "expected a positive finite radius in metres, found -1");
  EXPECT_EQ(readAoRadiusM("0.25").value(), 0.25f);
  EXPECT_EQ(readAoRadiusM("2e-1").value(), 0.2f);
  for (const char* bad : {"", "x", "0.5m", " 0.5", "-1", "0", "nan", "inf", "1e999"})
    EXPECT_EQ(readAoRadiusM(bad).error().message,
              std::string("expected a positive finite radius in metres, found \"") + bad + "\"")
        << bad;
}

TEST(AoChoice, IntensityIsFiniteAndNotNegative) {
  EXPECT_EQ(checkAoIntensity(1.0).value(), 1.0f);
  EXPECT_EQ(checkAoIntensity(0.0).value(), 0.0f);
  EXPECT_EQ(checkAoIntensity(2.5).value(), 2.5f);
  for (double bad : {-0.01, kNaN, kInf, 1e300}) EXPECT_FALSE(checkAoIntensity(bad)) << bad;
  EXPECT_EQ(checkAoIntensity(-1).error().message,
            "expected a finite exponent >= 0 (1: the AO as estimated, 0: no AO), found -1");
  EXPECT_EQ(readAoIntensity("2").value(), 2.0f);
  EXPECT_EQ(readAoIntensity("0").value(), 0.0f);
  for (const char* bad : {"", "two", "-1", "nan", "inf"})
    EXPECT_EQ(readAoIntensity(bad).error().message,
              std::string("expected a finite exponent >= 0 (1: the AO as estimated, 0: no AO), "
                          "found \"") +
                  bad + "\"")
        << bad;
}

}  // namespace
}  // namespace fovea::ao
