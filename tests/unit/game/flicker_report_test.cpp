#include "game/flicker_report.hpp"

#include <gtest/gtest.h>

using namespace fovea;
using namespace fovea::game;

TEST(FlickerReport, CsvWritesAStillFrameAsExactZeros) {
  FlickerRow still{.frame = 1, .timeSec = 1.0 / 30.0, .variant = "full-32"};
  still.gaze.positionPx = {320.5, 180.25};
  still.gaze.valid = true;
  FlickerRow moved{.frame = 1,
                   .timeSec = 1.0 / 30.0,
                   .variant = "gaze-s1",
                   .p99 = 0.0123456789,
                   .max = 2.5,
                   .above1 = 0.001,
                   .pooled = 0.05,
                   .changedPx = 42};
  moved.gaze.adjustment.scaleMultiplier = 2.0;
  EXPECT_EQ(flickerCsv({still, moved}),
            "frame,time_s,variant,p99,max,above1,pooled,changed_px,gaze_x,gaze_y,gaze_valid,"
            "s_multiplier,full_quality\n"
            "1,0.0333,full-32,0,0,0,0,0,320.5000,180.2500,1,1.0000,0\n"
            "1,0.0333,gaze-s1,0.0123457,2.5,0.001,0.05,42,0.0000,0.0000,0,2.0000,0\n");
}

TEST(FlickerReport, TallyGivesPerFrameFiguresAndThePooledPercentile) {
  // Two variants, three frames of 100 pixels each.
  FlickerTally tally({"full-32", "gaze-s1"}, 300);
  std::vector<float> zeros(100, 0.0f);
  for (int f = 1; f <= 3; ++f) tally.add(0, {.frame = f, .variant = "full-32"}, zeros);
  // gaze-s1: frame p99s 0.5, 2, 0.5; frame 2 has 5 pixels at 2 and one at 4.
  std::vector<float> calm(100, 0.1f), busy(100, 0.1f);
  std::fill(busy.begin(), busy.begin() + 5, 2.0f);
  busy[50] = 4.0f;
  tally.add(1, {.frame = 1, .variant = "gaze-s1", .p99 = 0.5, .max = 0.1}, calm);
  tally.add(1, {.frame = 2, .variant = "gaze-s1", .p99 = 2.0, .max = 4.0}, busy);
  tally.add(1, {.frame = 3, .variant = "gaze-s1", .p99 = 0.5, .max = 0.1}, calm);
  const std::vector<VariantFlicker> s = tally.summaries();
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].variant, "full-32");
  EXPECT_EQ(s[0].frames, 3);
  EXPECT_EQ(s[0].meanP99, 0.0);
  EXPECT_EQ(s[0].pooledP99, 0.0);
  EXPECT_EQ(s[1].frames, 3);
  EXPECT_DOUBLE_EQ(s[1].meanP99, 1.0);
  EXPECT_EQ(s[1].maxP99, 2.0);
  EXPECT_DOUBLE_EQ(s[1].shareP99Above1, 1.0 / 3.0);
  EXPECT_EQ(s[1].max, 4.0);
  // 300 pixels pooled, 6 above 0.1: the nearest-rank p99 (rank 297 of 300)
  // is the 4th largest, 2.
  EXPECT_EQ(s[1].pooledP99, 2.0);
  const std::string text = describeFlicker(s, "header", "check: ok");
  EXPECT_NE(text.find("header\n"), std::string::npos);
  EXPECT_NE(text.find("gaze-s1"), std::string::npos);
  EXPECT_NE(text.find("33.3%"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 10), "check: ok\n");
}
