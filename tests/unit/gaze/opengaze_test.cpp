// The Open Gaze API client against a loopback fake Gazepoint server that
// streams at 250 Hz, sends half records, garbage, oversized lines and unknown
// tags, stops answering, and disconnects and comes back.
#include <cmath>
#include <cstdio>
#include <thread>

#include <gtest/gtest.h>

#include "engine/gaze/opengaze_device.hpp"
#include "engine/gaze/opengaze_protocol.hpp"
#include "tests/unit/gaze/loopback.hpp"

namespace fovea::gaze {
namespace {

using testing::FrameLoop;
using testing::LoopbackListener;

// Written here by hand (not with the client's code) as Gazepoint sends it.
std::string record(double time, double x, double y, int valid = 1) {
  char line[200];
  std::snprintf(line, sizeof line,
                "<REC TIME=\"%.5f\" FPOGX=\"%.5f\" FPOGY=\"%.5f\" FPOGS=\"%.5f\" FPOGD=\"0.10\" "
                "FPOGID=\"3\" FPOGV=\"%d\" />\r\n",
                time, x, y, time, valid);
  return line;
}

void sleepMs(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// Streams `count` records at 250 Hz; x encodes the index so every sample can be checked.
void stream(int fd, int count, double x0, double y, double& time) {
  for (int i = 0; i < count; ++i) {
    testing::writeAll(fd, record(time, x0 + 0.001 * i, y));
    time += 0.004;
    sleepMs(4);
  }
}

OpenGazeSettings settingsFor(int port) {
  OpenGazeSettings settings;
  settings.port = port;
  settings.screenPx = {1280, 720};
  settings.stallTimeout = std::chrono::milliseconds(300);
  settings.backoffMin = std::chrono::milliseconds(20);
  settings.backoffMax = std::chrono::milliseconds(200);
  return settings;
}

size_t countWithY(const std::vector<GazeSample>& samples, double yPx) {
  return size_t(std::count_if(samples.begin(), samples.end(), [&](const GazeSample& s) {
    return std::abs(s.positionPx.y - yPx) < 1e-6;
  }));
}

TEST(OpenGazeProtocol, ParsesRecordsAndRejectsNonsense) {
  auto rec = parseOpenGazeRecord(
      "<REC TIME=\"1.5\" FPOGX=\"0.25\" FPOGY=\"0.75\" FPOGV=\"1\" NEW=\"x\" />");
  ASSERT_TRUE(rec) << rec.error().message;
  auto point = openGazePoint(*rec);
  ASSERT_TRUE(point && *point);
  EXPECT_EQ((*point)->xFraction, 0.25);
  EXPECT_EQ((*point)->yFraction, 0.75);
  EXPECT_EQ((*point)->trackerTimeSec, 1.5);
  EXPECT_TRUE((*point)->valid);
  auto ack = parseOpenGazeRecord("<ACK ID=\"ENABLE_SEND_DATA\" STATE=\"1\" />");
  ASSERT_TRUE(ack);
  EXPECT_FALSE(openGazePoint(*ack).value().has_value());  // not a point: ignored
  EXPECT_EQ(openGazeSetCommand("ENABLE_SEND_DATA", 1),
            "<SET ID=\"ENABLE_SEND_DATA\" STATE=\"1\" />\r\n");
  const std::pair<const char*, const char*> bad[] = {
      {"hello", "column 1: expected '<' starting a record, found \"hello\""},
      {"<REC FPOGX=0.5 />", "column 11: expected =\" after the attribute name"},
      {"<REC FPOGX=\"0.5 />", "expected a closing '\"'"},
      {"<REC FPOGX=\"0.5\"", "expected ' NAME=\"value\"' or '/>'"},
      {"< REC />", "expected a tag name"},
  };
  for (const auto& [line, why] : bad) {
    auto parsed = parseOpenGazeRecord(line);
    ASSERT_FALSE(parsed) << line;
    EXPECT_NE(parsed.error().message.find(why), std::string::npos) << parsed.error().message;
  }
  auto noX = openGazePoint(parseOpenGazeRecord("<REC FPOGY=\"1\" />").value());
  ASSERT_FALSE(noX);
  EXPECT_NE(noX.error().message.find("without FPOGX/FPOGY"), std::string::npos);
  auto notNumber = openGazePoint(parseOpenGazeRecord("<REC FPOGX=\"abc\" FPOGY=\"1\" />").value());
  ASSERT_FALSE(notNumber);
  EXPECT_NE(notNumber.error().message.find("expected numbers, found \"abc\""), std::string::npos);
}

TEST(OpenGazeProtocol, SplitterCopesWithSplitJoinedAndOversizedLines) {
  LineSplitter splitter(16);
  std::vector<std::string> lines;
  const auto collect = [&](std::string_view line) { lines.emplace_back(line); };
  splitter.feed("ab", collect);
  splitter.feed("c\r\nde\nf", collect);
  splitter.feed("\r\n" + std::string(40, 'x'), collect);
  splitter.feed(std::string(40, 'y') + "\r\nok\r\n", collect);
  EXPECT_EQ(lines, (std::vector<std::string>{"abc", "de", "f", "ok"}));
  EXPECT_EQ(splitter.oversizedLines(), 1u);
}

TEST(OpenGazeDevice, StreamsAndSkipsMalformedInput) {
  LoopbackListener listener;
  std::string commands;
  double time = 100.0;
  std::jthread server([&] {
    const int fd = listener.accept(5000);
    ASSERT_GE(fd, 0);
    commands = testing::readLines(fd, 3, 2000);
    stream(fd, 20, 0.100, 0.2, time);                                          // 20 good
    testing::writeAll(fd, "<ACK ID=\"ENABLE_SEND_DATA\" STATE=\"1\" />\r\n");  // ignored
    testing::writeAll(fd, "<CAL ID=\"CALIB_RESULT\" />\r\n");                  // ignored
    testing::writeAll(fd, "hello world\r\n");                                  // malformed
    const std::string split = record(time, 0.5, 0.2);  // 1 good, in three pieces
    time += 0.004;
    testing::writeAll(fd, split.substr(0, 10));
    sleepMs(15);
    testing::writeAll(fd, split.substr(10, 30));
    sleepMs(15);
    testing::writeAll(fd, split.substr(40));
    std::string three;  // 3 good in one write
    for (int i = 0; i < 3; ++i, time += 0.004) three += record(time, 0.6 + 0.001 * i, 0.2);
    testing::writeAll(fd, three);
    testing::writeAll(fd, std::string(10000, 'A') + "\r\n");  // malformed: oversized
    testing::writeAll(fd, "<REC FPOGX=\"abc\" FPOGY=\"0.2\" FPOGV=\"1\" />\r\n");  // malformed
    testing::writeAll(fd, std::string("\x00\xff<<>>\r\n", 8));                     // malformed
    testing::writeAll(
        fd, "<REC TIME=\"200.0\" FPOGX=\"0.7\" FPOGY=\"0.2\" FOO=\"1\" FPOGV=\"1\" BAR=\"\" />\n");
    testing::writeAll(fd, "<REC FPOGX=\"0\" FPOGY=\"0\" FPOGV=\"0\" />\r\n");  // invalid sample
    testing::waitPeerClosed(fd, 3000);
    ::close(fd);
  });
  OpenGazeDevice device(settingsFor(listener.port()));
  FrameLoop loop(device);
  const bool done = loop.runUntil([](const auto& s) { return s.size() >= 26; }, 5.0);
  ASSERT_TRUE(done) << "got " << loop.samples.size() << " samples";
  EXPECT_EQ(commands,
            "<SET ID=\"ENABLE_SEND_POG_FIX\" STATE=\"1\" />\r\n"
            "<SET ID=\"ENABLE_SEND_TIME\" STATE=\"1\" />\r\n"
            "<SET ID=\"ENABLE_SEND_DATA\" STATE=\"1\" />\r\n");
  const auto& s = loop.samples;
  ASSERT_EQ(s.size(), 26u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_NEAR(s[i].positionPx.x, (0.100 + 0.001 * i) * 1280.0, 1e-6) << i;
    EXPECT_NEAR(s[i].positionPx.y, 0.2 * 720.0, 1e-6);
    EXPECT_TRUE(s[i].valid);
    EXPECT_EQ(s[i].source, GazeSource::opengaze);
    // Tracker TIME spacing is 4 ms. On the steady clock a gap is exactly that
    // once the offset estimate has settled, and shorter while it improves
    // (the offset is the smallest arrival delay seen so far, and on a loaded
    // machine the first records may be read late): never longer, never negative.
    if (i > 0) {
      const double gap = s[i].timeSec - s[i - 1].timeSec;
      EXPECT_GE(gap, 0.0) << i;
      EXPECT_LE(gap, 0.004 + 1e-9) << i;
    }
  }
  EXPECT_NEAR(s[20].positionPx.x, 0.5 * 1280.0, 1e-6);
  EXPECT_NEAR(s[23].positionPx.x, 0.602 * 1280.0, 1e-6);
  EXPECT_NEAR(s[24].positionPx.x, 0.7 * 1280.0, 1e-6);
  EXPECT_FALSE(s[25].valid);
  const auto stats = device.stats();
  EXPECT_EQ(stats.malformed, 4u);
  EXPECT_EQ(stats.ignored, 2u);
  EXPECT_EQ(stats.dropped, 0u);
  EXPECT_TRUE(stats.connected);
  std::printf(
      "opengaze stream: %zu samples, %llu malformed, %llu ignored, longest poll %.3f ms over %d "
      "polls\n",
      s.size(), static_cast<unsigned long long>(stats.malformed),
      static_cast<unsigned long long>(stats.ignored), loop.longestPollMs, loop.polls);
}

TEST(OpenGazeDevice, ReconnectsWhenTheTrackerStopsAnswering) {
  LoopbackListener listener;
  std::jthread server([&] {
    double time = 0.0;
    int fd = listener.accept(5000);
    ASSERT_GE(fd, 0);
    testing::readLines(fd, 3, 2000);
    stream(fd, 10, 0.1, 0.25, time);
    // Silence, connection open: the client must give up on it (stall timeout).
    EXPECT_TRUE(testing::waitPeerClosed(fd, 4000));
    ::close(fd);
    fd = listener.accept(5000);
    ASSERT_GE(fd, 0);
    testing::readLines(fd, 3, 2000);
    time = 0.0;  // a restarted tracker clock
    stream(fd, 10, 0.5, 0.75, time);
    testing::waitPeerClosed(fd, 3000);
    ::close(fd);
  });
  OpenGazeDevice device(settingsFor(listener.port()));
  FrameLoop loop(device);
  const bool done =
      loop.runUntil([](const auto& s) { return countWithY(s, 0.75 * 720) >= 10; }, 8.0);
  ASSERT_TRUE(done) << loop.samples.size() << " samples";
  EXPECT_EQ(countWithY(loop.samples, 0.25 * 720), 10u);
  EXPECT_GE(device.stats().reconnects, 1u);
  std::printf("opengaze stall: reconnected %llu time(s), longest poll %.3f ms over %d polls\n",
              static_cast<unsigned long long>(device.stats().reconnects), loop.longestPollMs,
              loop.polls);
}

TEST(OpenGazeDevice, RecoversAfterTheTrackerDisconnectsAndComesBack) {
  LoopbackListener listener;
  const int port = listener.port();
  std::jthread server([&] {
    double time = 0.0;
    int fd = listener.accept(5000);
    ASSERT_GE(fd, 0);
    testing::readLines(fd, 3, 2000);
    stream(fd, 10, 0.1, 0.25, time);
    ::close(fd);       // disconnect ...
    listener.close();  // ... and refuse connections for a while
    sleepMs(400);
    listener.listen(port);
    fd = listener.accept(5000);
    ASSERT_GE(fd, 0);
    testing::readLines(fd, 3, 2000);
    stream(fd, 10, 0.5, 0.75, time);
    testing::waitPeerClosed(fd, 3000);
    ::close(fd);
  });
  OpenGazeDevice device(settingsFor(port));
  FrameLoop loop(device);
  const bool done =
      loop.runUntil([](const auto& s) { return countWithY(s, 0.75 * 720) >= 10; }, 8.0);
  ASSERT_TRUE(done) << loop.samples.size() << " samples";
  EXPECT_EQ(countWithY(loop.samples, 0.25 * 720), 10u);
  EXPECT_GE(device.stats().reconnects, 2u);  // at least one refused attempt in between
  for (size_t i = 1; i < loop.samples.size(); ++i)
    EXPECT_TRUE(std::isfinite(loop.samples[i].timeSec));
  std::printf("opengaze disconnect: %llu reconnect attempts, longest poll %.3f ms over %d polls\n",
              static_cast<unsigned long long>(device.stats().reconnects), loop.longestPollMs,
              loop.polls);
}

TEST(OpenGazeDevice, NoTrackerMeansNoSamplesAndNoBlocking) {
  int port = 0;
  {
    LoopbackListener probe;  // a port that was free a moment ago, now closed
    port = probe.port();
  }
  OpenGazeDevice device(settingsFor(port));
  FrameLoop loop(device);
  loop.runUntil([](const auto&) { return false; }, 0.3);
  EXPECT_TRUE(loop.samples.empty());
  EXPECT_FALSE(device.stats().connected);
  EXPECT_GE(device.stats().reconnects, 1u);
  std::printf("opengaze absent: %llu attempts in 0.3 s, longest poll %.3f ms\n",
              static_cast<unsigned long long>(device.stats().reconnects), loop.longestPollMs);
}

}  // namespace
}  // namespace fovea::gaze
