// `fovea bench --gaze observer[:SEED]` (tools/bench/bench_gazes): the
// still-camera sequence's gaze, one frame every 1/30 s of the synthetic
// observer's scan path. Checked against the observer's own ground truth, a
// second observer with the same seed: in fixations the replayed, filtered
// gaze sits where the eye looked at that frame's time.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/gaze/synthetic_observer.hpp"
#include "tools/bench/bench_gazes.hpp"

namespace fovea::tools {
namespace {

constexpr int kFrames = 31;  // one second at 30 Hz

TEST(BenchObserver, FramesFollowTheObserversFixationsAtThirtyHertz) {
  const auto display = foveation::DisplayGeometry::paper().withRenderSize({640, 360});
  auto choices = readGazeChoices("observer:4");
  ASSERT_TRUE(choices) << choices.error().message;
  const auto gazes = placeGazes(*choices, display, kFrames);
  ASSERT_EQ(gazes.size(), 1u);
  EXPECT_EQ(gazes[0].name, "observer-4");
  ASSERT_EQ(gazes[0].path.size(), static_cast<std::size_t>(kFrames));

  // The truth at each frame's time t = f / 30: the last sample at or before it.
  gaze::SyntheticObserverSettings settings;
  settings.seed = 4;
  gaze::SyntheticObserver truth(display, settings);
  int fixationFrames = 0, onTarget = 0;
  double travelledDeg = 0.0;
  gaze::ObservedSample last = truth.next();
  for (int f = 0; f < kFrames; ++f) {
    const double t = f / 30.0;
    while (truth.nextTimeSec() <= t + 1e-9) last = truth.next();
    if (f > 0)
      travelledDeg = std::max(travelledDeg, display.eccentricityDeg(gazes[0].path[f].positionPx,
                                                                    gazes[0].path[0].positionPx));
    if (last.truth != gaze::ObserverTruth::fixation) continue;
    ++fixationFrames;
    const double errorDeg = display.eccentricityDeg(gazes[0].path[f].positionPx, last.truePx);
    onTarget += errorDeg < 1.0 ? 1 : 0;
  }
  // Fixations of 200-400 ms and saccades of 3-15 deg: most frames fixate,
  // and within a second the gaze has moved by at least one saccade.
  EXPECT_GT(fixationFrames, kFrames / 2);
  EXPECT_GE(onTarget, fixationFrames * 3 / 4) << onTarget << " of " << fixationFrames;
  EXPECT_GT(travelledDeg, 3.0);
  EXPECT_EQ(gazes[0].px, gazes[0].path.back().positionPx);
}

TEST(BenchObserver, ABadSeedIsRefused) {
  auto choices = readGazeChoices("center,observer:x");
  ASSERT_FALSE(choices);
  EXPECT_NE(choices.error().message.find("--gaze observer:x: the seed:"), std::string::npos)
      << choices.error().message;
}

}  // namespace
}  // namespace fovea::tools
