#include "game/tour_report.hpp"

#include <gtest/gtest.h>

#include "engine/graph/pass_kind.hpp"

using namespace fovea;
using namespace fovea::game;

namespace {

gpu::FrameTimings timings(double ssao, double rest) {
  gpu::FrameTimings t;
  t.mode = gpu::TimingMode::fenced;
  t.frame = 1;
  t.passes = {{"gbuffer", rest, graph::passKindTag(graph::PassKind::gbuffer)},
              {"ssao", ssao, graph::passKindTag(graph::PassKind::aoEstimator)}};
  return t;
}

}  // namespace

TEST(TourReport, RatiosAreMediansOverTimedPairsAfterTheWarmup) {
  std::vector<TourRow> rows;
  // Frame 0 (the warm-up, shaders compiling): full 500 + 90, gaze 400 + 90;
  // frame 1: full 10 + 2, gaze 5 + 2; frame 2: full 12 + 2, gaze 6 + 2;
  // frame 3: full 100 + 2 (an outlier), gaze 7 + 2; frame 4: gaze untimed.
  const double full[] = {500, 10, 12, 100}, gaze[] = {400, 5, 6, 7}, rest[] = {90, 2, 2, 2};
  for (int f = 0; f < 4; ++f) {
    rows.push_back(
        {f, f * 0.5, passes::AoMode::full, {1, 2}, true, 32.0, timings(full[f], rest[f])});
    rows.push_back(
        {f, f * 0.5, passes::AoMode::gaze, {1, 2}, true, 20.0, timings(gaze[f], rest[f])});
  }
  rows.push_back({4, 2.0, passes::AoMode::gaze, {1, 2}, true, 18.0, std::nullopt});
  const TourSummary s = summariseTour(rows);
  EXPECT_EQ(s.timedPairs, 3);
  EXPECT_EQ(s.firstTimedFrame, 1);
  EXPECT_EQ(s.lastTimedFrame, 3);
  EXPECT_DOUBLE_EQ(s.aoMsFull, 12.0);
  EXPECT_DOUBLE_EQ(s.aoMsGaze, 6.0);
  EXPECT_DOUBLE_EQ(s.aoRatio(), 0.5);
  EXPECT_DOUBLE_EQ(s.frameMsFull, 14.0);
  EXPECT_DOUBLE_EQ(s.frameMsGaze, 8.0);
  EXPECT_DOUBLE_EQ(s.frameRatio(), 8.0 / 14.0);
  EXPECT_DOUBLE_EQ(s.meanSamplesGaze, (20.0 * 4 + 18.0) / 5);
  EXPECT_EQ(s.samplesFull, 32.0);
  // The summary names the frames its medians are of (frames.csv's numbering).
  EXPECT_NE(
      describeSummary(s, "h").find(
          "times: median of frames 1\u20133 of frames.csv, after 1 warm-up frame(s) not timed"),
      std::string::npos)
      << describeSummary(s, "h");
}

TEST(TourReport, CsvRowsAndEmptyTimings) {
  std::vector<TourRow> rows = {
      {0, 0.0, passes::AoMode::gaze, {640, 360}, true, 19.5, timings(4, 1)},
      {1, 0.25, passes::AoMode::full, {641, 361}, false, 32.0, std::nullopt}};
  const std::string csv = tourCsv(rows);
  EXPECT_EQ(csv,
            "frame,time_s,mode,gaze_x,gaze_y,gaze_valid,mean_samples,ao_ms,frame_ms,passes\n"
            "0,0.0000,gaze,640.0000,360.0000,1,19.5000,4.0000,5.0000,gbuffer=1.0000;ssao=4.0000\n"
            "1,0.2500,full,641.0000,361.0000,0,32.0000,,,\n");
}

TEST(TourReport, NothingTimedGivesZeroRatios) {
  const TourSummary s = summariseTour({});
  EXPECT_EQ(s.timedPairs, 0);
  EXPECT_EQ(s.aoRatio(), 0.0);
  EXPECT_NE(describeSummary(s, "h").find("ratio gaze/full 0.000"), std::string::npos);
}
