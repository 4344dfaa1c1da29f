// GazeTracker::update: the one place a tracker's samples become the
// renderer's FoveaGaze (position, validity and the widening in force).
#include "engine/gaze/gaze_tracker.hpp"

#include <gtest/gtest.h>

#include "engine/gaze/trace_device.hpp"

namespace fovea::gaze {
namespace {

const auto display = foveation::DisplayGeometry::paper();

// A 250 Hz trace: a fixation at (100, 200) from `startSec` for 0.5 s, then nothing.
GazeTrace fixationThenNothing(double startSec) {
  GazeTrace trace{display, {}};
  for (int i = 0; i <= 125; ++i)
    trace.samples.push_back({startSec + i / 250.0, {100.0, 200.0}, true});
  return trace;
}

TEST(GazeTracker, FoveaGazeFollowsAFixationThenFallsBackToFullQualityWhenLost) {
  double now = 0.0;
  GazeTracker tracker(std::make_unique<TraceReplayDevice>(
                          fixationThenNothing(0.0), "fixation", [&] { return now; }, 0.0),
                      display);
  for (int frame = 1; frame <= 30; ++frame) {
    now = frame / 60.0;
    tracker.update(now);
  }
  EXPECT_EQ(tracker.foveaGaze(), (foveation::FoveaGaze{{100.0, 200.0}, true, {1.0, false, false}}));
  for (int frame = 31; frame <= 120; ++frame) {  // 1.5 s without samples
    now = frame / 60.0;
    tracker.update(now);
  }
  const foveation::FoveaGaze& lost = tracker.foveaGaze();
  EXPECT_FALSE(lost.valid);
  EXPECT_EQ(lost.positionPx, glm::dvec2(100.0, 200.0)) << "a lost gaze keeps its last position";
  EXPECT_EQ(lost.adjustment, (foveation::FoveaAdjustment{1.0, true, false}));
  EXPECT_EQ(tracker.gaze().state, GazeState::lost);
}

TEST(GazeTracker, RestsAtTheScreenCentreBeforeTheFirstSample) {
  double now = 0.0;
  GazeTracker tracker(std::make_unique<TraceReplayDevice>(
                          fixationThenNothing(1.0), "late", [&] { return now; }, 0.0),
                      display);
  EXPECT_EQ(tracker.foveaGaze().positionPx, display.centrePx());
  now = 0.5;
  const foveation::FoveaGaze& waiting = tracker.update(now);
  EXPECT_EQ(waiting.positionPx, display.centrePx());
  EXPECT_FALSE(waiting.valid);
  EXPECT_TRUE(waiting.adjustment.fullQuality) << "no gaze yet: the fallback";
  now = 1.2;
  EXPECT_EQ(tracker.update(now).positionPx, glm::dvec2(100.0, 200.0));
}

}  // namespace
}  // namespace fovea::gaze
