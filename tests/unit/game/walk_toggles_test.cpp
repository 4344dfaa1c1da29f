// The AO switches' rule for the multi-rate mode, which has no GTAO: the
// switch that came last wins (game/walk_toggles.hpp).
#include "game/walk_toggles.hpp"

#include <gtest/gtest.h>

namespace fovea::game {
namespace {

passes::GdSsaoSettings ao(passes::AoMode mode, ao::AoEstimator estimator) {
  passes::GdSsaoSettings s;
  s.mode = mode;
  s.estimator = estimator;
  return s;
}

TEST(KeepAoRunnable, ChoosingMultirateWithGtaoPicksTheHemisphereEstimator) {
  const auto before = ao(passes::AoMode::gaze, ao::AoEstimator::gtao);
  auto now = ao(passes::AoMode::multirate, ao::AoEstimator::gtao);
  EXPECT_STREQ(keepAoRunnable(now, before),
               "multirate runs the hemisphere estimator: estimator hemisphere");
  EXPECT_EQ(now.mode, passes::AoMode::multirate);
  EXPECT_EQ(now.estimator, ao::AoEstimator::hemisphere);
}

TEST(KeepAoRunnable, ChoosingGtaoInMultirateModeGoesBackToGazeMode) {
  const auto before = ao(passes::AoMode::multirate, ao::AoEstimator::hemisphere);
  auto now = ao(passes::AoMode::multirate, ao::AoEstimator::gtao);
  EXPECT_STREQ(keepAoRunnable(now, before), "gtao does not run at multiple rates: AO mode gaze");
  EXPECT_EQ(now.mode, passes::AoMode::gaze);
  EXPECT_EQ(now.estimator, ao::AoEstimator::gtao);
}

TEST(KeepAoRunnable, EveryOtherCombinationIsLeftAsItIs) {
  for (passes::AoMode mode :
       {passes::AoMode::off, passes::AoMode::full, passes::AoMode::gaze, passes::AoMode::multirate})
    for (ao::AoEstimator estimator : {ao::AoEstimator::hemisphere, ao::AoEstimator::gtao}) {
      if (mode == passes::AoMode::multirate && estimator == ao::AoEstimator::gtao) continue;
      auto now = ao(mode, estimator);
      EXPECT_EQ(keepAoRunnable(now, now), nullptr);
      EXPECT_EQ(now.mode, mode);
      EXPECT_EQ(now.estimator, estimator);
    }
}

}  // namespace
}  // namespace fovea::game
