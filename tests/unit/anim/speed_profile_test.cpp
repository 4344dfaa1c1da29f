#include "engine/anim/speed_profile.hpp"

#include <limits>

#include <gtest/gtest.h>

using fovea::anim::SpeedProfile;

TEST(SpeedProfile, QuarterRampsByHand) {
  // r = 1/4: cruise speed 1/(1 − 1/4) = 4/3; after the ramp 1/2·(4/3)·(1/4) = 1/6.
  const SpeedProfile profile{0.25};
  EXPECT_DOUBLE_EQ(profile.distanceAt(0.0), 0.0);
  EXPECT_NEAR(profile.distanceAt(0.25), 1.0 / 6.0, 1e-12);
  EXPECT_NEAR(profile.distanceAt(0.5), 0.5, 1e-12);
  EXPECT_NEAR(profile.distanceAt(0.75), 5.0 / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(profile.distanceAt(1.0), 1.0);
  EXPECT_NEAR(profile.speedAt(0.5), 4.0 / 3.0, 1e-12);
  EXPECT_NEAR(profile.speedAt(0.125), 2.0 / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(profile.speedAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(profile.speedAt(1.0), 0.0);
}

TEST(SpeedProfile, NoRampIsConstantSpeed) {
  const SpeedProfile profile{0.0};
  EXPECT_DOUBLE_EQ(profile.distanceAt(0.3), 0.3);
  EXPECT_DOUBLE_EQ(profile.speedAt(0.0), 1.0);
}

TEST(SpeedProfile, ClampsOutsideAndNaN) {
  const SpeedProfile profile;
  EXPECT_DOUBLE_EQ(profile.distanceAt(-3.0), 0.0);
  EXPECT_DOUBLE_EQ(profile.distanceAt(7.0), 1.0);
  EXPECT_DOUBLE_EQ(profile.distanceAt(std::numeric_limits<double>::quiet_NaN()), 0.0);
}
