// Gaze inputs that claim sizes far beyond what they send: a Pupil payload
// whose msgpack lengths claim 4 GB, an Open Gaze line of 100 MB without a
// newline from a real loopback peer, a trace file of 300 MB. Each gives an
// error (or a counted malformed line) within a few hundred MB of memory.
#include <atomic>
#include <thread>

#include "engine/gaze/opengaze_device.hpp"
#include "engine/gaze/pupil_protocol.hpp"
#include "engine/gaze/trace_file.hpp"
#include "tests/unit/gaze/loopback.hpp"
#include "tests/unit/limits/bounded_memory.hpp"
#include "tests/unit/limits/scratch.hpp"

namespace fovea::gaze {
namespace {

std::string pupilError(const std::string& payload) {
  auto points = parsePupilMessage("gaze.3d.01.", payload);
  return points ? std::string() : points.error().message;
}

// msgpack headers (big-endian 32-bit lengths) claiming 0xFFFFFFFF of their kind.
TEST(GazeLimits, PupilPayloadClaiming4GbStringIsRefused) {
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [] { return pupilError(std::string("\xdb\xff\xff\xff\xff", 5)); }, "not a msgpack value");
}

TEST(GazeLimits, PupilPayloadClaiming4GbBinaryIsRefused) {
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [] { return pupilError(std::string("\xc6\xff\xff\xff\xff", 5)); }, "not a msgpack value");
}

TEST(GazeLimits, PupilPayloadClaiming4GArrayElementsIsRefused) {
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [] { return pupilError(std::string("\xdd\xff\xff\xff\xff", 5)); }, "not a msgpack value");
}

TEST(GazeLimits, PupilPayloadClaiming4GMapEntriesIsRefused) {
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [] { return pupilError(std::string("\xdf\xff\xff\xff\xff", 5)); }, "not a msgpack value");
}

TEST(GazeLimits, TraceFileOf300MbIsRefusedUnread) {
  const auto file = limits_test::sparseScratch("huge_trace.csv", std::uintmax_t(300) << 20);
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] {
        auto trace = readTraceFile(file);
        return trace ? std::string() : trace.error().message;
      },
      "314572800 bytes; fovea reads at most 268435456 bytes of gaze trace");
}

// A real Open Gaze client against a loopback peer that sends 100 MB without
// a newline, then one good record: the long line is counted as malformed
// and dropped as it arrives, and the record after it still comes through.
std::string openGazeAfterHundredMegabyteLine() {
  testing::LoopbackListener listener;
  std::atomic<bool> sent{false};
  std::jthread peer([&] {
    const int fd = listener.accept(5000);
    if (fd < 0) return;
    const std::string block(1 << 16, 'A');
    for (std::size_t done = 0; done < (std::size_t(100) << 20); done += block.size())
      testing::writeAll(fd, block);
    testing::writeAll(fd, "\r\n<REC FPOGX=\"0.5\" FPOGY=\"0.25\" FPOGV=\"1\" />\r\n");
    sent = true;
    testing::waitPeerClosed(fd, 20000);
    ::close(fd);
  });
  OpenGazeSettings settings;
  settings.port = listener.port();
  settings.stallTimeout = std::chrono::milliseconds(5000);
  OpenGazeDevice device(settings);
  testing::FrameLoop loop(device);
  const bool got = loop.runUntil([](const auto& s) { return !s.empty(); }, 60.0);
  const auto stats = device.stats();
  if (!got) return "";  // "accepted": no record arrived, the test fails on the kind
  if (stats.malformed != 1 || loop.samples.front().positionPx.x != 640.0)
    return "unexpected: " + std::to_string(stats.malformed) + " malformed";
  return core::concat("100 MB line counted as malformed (", stats.malformed,
                      "), then the record at x = ", loop.samples.front().positionPx.x, " px");
}

TEST(GazeLimits, OpenGazeLineOf100MbWithoutNewlineIsDroppedInBoundedMemory) {
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(openGazeAfterHundredMegabyteLine,
                                        "100 MB line counted as malformed (1)");
}

}  // namespace
}  // namespace fovea::gaze
