// Trace files: exact round trip, and errors that name the line.
#include "engine/gaze/trace_file.hpp"

#include <filesystem>
#include <limits>

#include <gtest/gtest.h>

#include "engine/core/file.hpp"
#include "engine/gaze/trace_device.hpp"

namespace fovea::gaze {
namespace {

const std::string kHeader =
    "# fovea gaze trace v1\n"
    "# display width_cm=51 height_cm=28.5 distance_cm=65 native=1920x1080 render=1280x720\n"
    "time_s,x_px,y_px,valid\n";

TEST(Trace, ParsesHandWrittenFile) {
  auto trace = parseTrace(kHeader + "0,640,360,1\n0.004,641.5,359.25,1\r\n0.008,0,0,0\n", "t.csv");
  ASSERT_TRUE(trace) << trace.error().message;
  EXPECT_EQ(trace->display, foveation::DisplayGeometry::paper());
  ASSERT_EQ(trace->samples.size(), 3u);
  EXPECT_EQ(trace->samples[1], (TraceSample{0.004, {641.5, 359.25}, true}));
  EXPECT_FALSE(trace->samples[2].valid);
}

TEST(Trace, RecordReplayRoundTripIsExact) {
  // Awkward doubles on purpose: thirds, tiny and huge magnitudes, negative zero, NaN when invalid.
  GazeTrace trace{
      foveation::DisplayGeometry::make(33.3, 20.1, 57.7, {2560, 1440}, {1707, 960}).value(), {}};
  double t = 0.0;
  for (int i = 0; i < 500; ++i) {
    t += 1.0 / 3.0 / 250.0 * (1 + i % 3);
    trace.samples.push_back(
        {t, {1280.0 / 3.0 + i * 1e-7, -1e-300 * i + 7e5 / (i + 1)}, i % 17 != 0});
  }
  trace.samples.push_back({t, {-0.0, 1.0 / 7.0}, true});  // a duplicate time is allowed
  const auto path = std::filesystem::temp_directory_path() / "fovea_trace_round_trip.csv";
  ASSERT_TRUE(writeTraceFile(path, trace));
  auto back = readTraceFile(path);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(*back, trace);  // bit for bit
  // Replay through the device with a virtual clock at start 0: the same samples.
  double now = 0.0;
  TraceReplayDevice replay(
      *back, "round trip", [&] { return now; }, 0.0);
  std::vector<GazeSample> out;
  for (now = 0.0; now <= t + 0.02; now += 1.0 / 60.0) replay.poll(out);
  ASSERT_EQ(out.size(), trace.samples.size());
  for (size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].timeSec, trace.samples[i].timeSec);
    EXPECT_EQ(out[i].positionPx, trace.samples[i].positionPx);
    EXPECT_EQ(out[i].valid, trace.samples[i].valid);
  }
  // And recording the replay gives the same trace again.
  now = 0.0;
  TraceRecorder recorder(std::make_unique<TraceReplayDevice>(
                             trace, "again", [&] { return now; }, 0.0),
                         trace.display, 0.0);
  out.clear();
  for (now = 0.0; now <= t + 0.02; now += 1.0 / 60.0) recorder.poll(out);
  EXPECT_EQ(recorder.trace(), trace);
  std::filesystem::remove(path);
}

struct BadTrace {
  const char* name;
  std::string text;
  std::string expected;  // a part of the message
};

TEST(Trace, ErrorsNameTheLine) {
  const std::string display =
      "# display width_cm=51 height_cm=28.5 distance_cm=65 native=1920x1080 render=1280x720\n";
  const BadTrace cases[] = {
      {"wrong magic", "# gaze v2\n",
       "bad.csv: line 1: expected the header \"# fovea gaze trace v1\""},
      {"no display", "# fovea gaze trace v1\ntime_s,x_px,y_px,valid\n",
       "bad.csv: line 2: expected \"# display width_cm=W"},
      {"display missing a key",
       "# fovea gaze trace v1\n# display width_cm=51 height_cm=28.5 native=1920x1080 "
       "render=1280x720\n",
       "bad.csv: line 2: expected \"# display"},
      {"display zero width",
       "# fovea gaze trace v1\n# display width_cm=0 height_cm=28.5 distance_cm=65 native=1920x1080 "
       "render=1280x720\n",
       "bad.csv: line 2: display: width must be a positive number of cm, found 0"},
      {"wrong columns", "# fovea gaze trace v1\n" + display + "t,x,y,v\n",
       "bad.csv: line 3: expected the columns \"time_s,x_px,y_px,valid\", found \"t,x,y,v\""},
      {"missing column", kHeader + "0,1,2,1\n0.1,5,1\n",
       "bad.csv: line 5: expected 4 columns (time_s,x_px,y_px,valid), found 3 in \"0.1,5,1\""},
      {"not a number", kHeader + "0,1,2,1\n0.1,abc,1,1\n",
       "bad.csv: line 5: column x_px: expected a number, found \"abc\""},
      {"negative time", kHeader + "-0.5,1,2,1\n",
       "bad.csv: line 4: column time_s: expected a time >= 0"},
      {"decreasing time", kHeader + "0.2,1,2,1\n0.1,1,2,1\n",
       "bad.csv: line 5: column time_s: time goes backwards, from 0.2 to 0.1"},
      {"bad valid", kHeader + "0.2,1,2,yes\n",
       "bad.csv: line 4: column valid: expected 0 or 1, found \"yes\""},
      {"valid NaN", kHeader + "0.2,nan,2,1\n",
       "bad.csv: line 4: a valid sample needs a finite position"},
      {"truncated header", "# fovea gaze trace v1\n",
       "bad.csv: line 2: the file ends inside the header"},
  };
  for (const auto& bad : cases) {
    auto parsed = parseTrace(bad.text, "bad.csv");
    ASSERT_FALSE(parsed) << bad.name;
    EXPECT_NE(parsed.error().message.find(bad.expected), std::string::npos)
        << bad.name << ": " << parsed.error().message;
  }
}

TEST(Trace, MissingFileNamesThePath) {
  auto missing = readTraceFile("/nonexistent/gaze.csv");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/gaze.csv"), std::string::npos);
}

}  // namespace
}  // namespace fovea::gaze
