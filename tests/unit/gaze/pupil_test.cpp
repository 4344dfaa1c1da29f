// The Pupil Labs Core client against a loopback fake Pupil Capture: a
// ROUTER socket plays Pupil Remote (so it can choose not to answer), a PUB
// socket streams msgpack gaze at 250 Hz.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <thread>

#define MSGPACK_NO_BOOST
#include <msgpack.hpp>
#include <zmq.hpp>

#include <gtest/gtest.h>

#include "engine/gaze/pupil_device.hpp"
#include "engine/gaze/pupil_protocol.hpp"
#include "tests/unit/gaze/loopback.hpp"

namespace fovea::gaze {
namespace {

using testing::FrameLoop;

// {"norm_pos": [x, y], "confidence": c, "timestamp": t}, packed by hand.
void packDatum(msgpack::packer<msgpack::sbuffer>& pack, double x, double y, double confidence,
               double time) {
  pack.pack_map(4);
  pack.pack(std::string("topic"));
  pack.pack(std::string("gaze.3d.01."));
  pack.pack(std::string("norm_pos"));
  pack.pack_array(2);
  pack.pack(x);
  pack.pack(y);
  pack.pack(std::string("confidence"));
  pack.pack(confidence);
  pack.pack(std::string("timestamp"));
  pack.pack(time);
}

std::string gazePayload(double x, double y, double confidence, double time) {
  msgpack::sbuffer buffer;
  msgpack::packer<msgpack::sbuffer> pack(buffer);
  packDatum(pack, x, y, confidence, time);
  return {buffer.data(), buffer.size()};
}

std::string surfacePayload(double x, double y, double time) {
  msgpack::sbuffer buffer;
  msgpack::packer<msgpack::sbuffer> pack(buffer);
  pack.pack_map(2);
  pack.pack(std::string("name"));
  pack.pack(std::string("screen"));
  pack.pack(std::string("gaze_on_surfaces"));
  pack.pack_array(2);
  packDatum(pack, x, y, 0.95, time);
  packDatum(pack, x + 0.0005, y, 0.95, time + 0.002);
  return {buffer.data(), buffer.size()};
}

// The fake Pupil Capture, all sockets on one thread (ZeroMQ sockets are not
// thread-safe). Each publish tick sends one message made by `makeMessage(i)`.
struct FakePupil {
  zmq::context_t context{1};
  std::atomic<int> ignoreRequests{0};  // SUB_PORT requests to leave unanswered
  std::atomic<bool> restartPublisher{false};
  std::atomic<int> requestsSeen{0};
  std::atomic<int> generation{0};  // increments when the publisher restarts
  int remotePort = 0;
  std::function<std::vector<std::string>(int index, int generation)> makeMessage;
  std::jthread thread;

  static int boundPort(zmq::socket_t& socket) {
    const std::string endpoint = socket.get(zmq::sockopt::last_endpoint);
    return std::stoi(endpoint.substr(endpoint.rfind(':') + 1));
  }

  void start() {
    zmq::socket_t remote(context, zmq::socket_type::router);
    remote.set(zmq::sockopt::linger, 0);
    remote.bind("tcp://127.0.0.1:*");
    remotePort = boundPort(remote);
    thread = std::jthread([this, remote = std::move(remote)](std::stop_token stop) mutable {
      auto publisher = std::make_unique<zmq::socket_t>(context, zmq::socket_type::pub);
      publisher->set(zmq::sockopt::linger, 0);
      publisher->bind("tcp://127.0.0.1:*");
      int pubPort = boundPort(*publisher);
      int index = 0;
      double next = core::steadySeconds();
      while (!stop.stop_requested()) {
        zmq::pollitem_t item{remote.handle(), 0, ZMQ_POLLIN, 0};
        zmq::poll(&item, 1, std::chrono::milliseconds(1));
        if (item.revents & ZMQ_POLLIN) {
          std::vector<zmq::message_t> request;
          zmq::message_t part;
          while (remote.recv(part, zmq::recv_flags::dontwait)) {
            const bool more = part.more();
            request.push_back(std::move(part));
            if (!more) break;
          }
          ++requestsSeen;
          // [identity, empty, "SUB_PORT"]
          const bool isSubPort = request.size() == 3 && request[2].to_string() == "SUB_PORT";
          if (isSubPort && ignoreRequests.load() > 0) {
            --ignoreRequests;
          } else if (isSubPort) {
            remote.send(request[0], zmq::send_flags::sndmore);
            remote.send(zmq::message_t(), zmq::send_flags::sndmore);
            remote.send(zmq::buffer(std::to_string(pubPort)));
          }
        }
        if (restartPublisher.exchange(false)) {  // Pupil Capture restarted on a new port
          publisher = std::make_unique<zmq::socket_t>(context, zmq::socket_type::pub);
          publisher->set(zmq::sockopt::linger, 0);
          publisher->bind("tcp://127.0.0.1:*");
          pubPort = boundPort(*publisher);
          ++generation;
          next = core::steadySeconds() + 0.5;  // silent for a while
        }
        if (core::steadySeconds() >= next) {
          next += 0.004;  // 250 Hz
          const auto frames = makeMessage(index++, generation.load());
          for (size_t f = 0; f < frames.size(); ++f)
            publisher->send(zmq::buffer(frames[f]), f + 1 < frames.size() ? zmq::send_flags::sndmore
                                                                          : zmq::send_flags::none);
        }
      }
    });
  }
};

PupilSettings settingsFor(int port, std::string surface = "") {
  PupilSettings settings;
  settings.port = port;
  settings.surface = std::move(surface);
  settings.screenPx = {1280, 720};
  settings.requestTimeout = std::chrono::milliseconds(300);
  settings.stallTimeout = std::chrono::milliseconds(300);
  settings.backoffMin = std::chrono::milliseconds(20);
  settings.backoffMax = std::chrono::milliseconds(200);
  return settings;
}

TEST(PupilProtocol, ParsesGazeAndSurfaceMessages) {
  auto gaze = parsePupilMessage("gaze.3d.01.", gazePayload(0.25, 0.75, 0.9, 12.5));
  ASSERT_TRUE(gaze) << gaze.error().message;
  ASSERT_EQ(gaze->size(), 1u);
  EXPECT_EQ((*gaze)[0].normPos, glm::dvec2(0.25, 0.75));
  EXPECT_EQ((*gaze)[0].confidence, 0.9);
  EXPECT_EQ((*gaze)[0].trackerTimeSec, 12.5);
  auto surface = parsePupilMessage("surfaces.screen", surfacePayload(0.5, 0.5, 3.0));
  ASSERT_TRUE(surface) << surface.error().message;
  ASSERT_EQ(surface->size(), 2u);
  EXPECT_EQ((*surface)[1].normPos.x, 0.5005);
  EXPECT_TRUE(parsePupilMessage("notify.calibration", "whatever")->empty());
}

TEST(PupilProtocol, RejectsNonsenseWithReasons) {
  msgpack::sbuffer wrongShape;
  msgpack::packer<msgpack::sbuffer> pack(wrongShape);
  pack.pack_map(2);
  pack.pack(std::string("norm_pos"));
  pack.pack_array(3);
  pack.pack(1);
  pack.pack(2);
  pack.pack(3);
  pack.pack(std::string("confidence"));
  pack.pack(1.0);
  const std::pair<std::string, std::string> bad[] = {
      {"\xc1 garbage", "not a msgpack value"},
      {"garbage", "6 bytes after the msgpack value"},  // "g" alone is the fixint 103
      {std::string(wrongShape.data(), wrongShape.size()),
       "expected \"norm_pos\" as an array of 2 numbers"},
      {gazePayload(0.1, 0.1, 0.9, 1.0) + "x", "1 bytes after the msgpack value"},
      {std::string(2 << 20, '\x90'), "expected at most 1048576"},
      {std::string("\x93\x01\x02\x03", 4), "expected a msgpack map"},
  };
  for (const auto& [payload, why] : bad) {
    auto parsed = parsePupilMessage("gaze.3d.0.", payload);
    ASSERT_FALSE(parsed) << why;
    EXPECT_NE(parsed.error().message.find("topic \"gaze.3d.0.\""), std::string::npos);
    EXPECT_NE(parsed.error().message.find(why), std::string::npos) << parsed.error().message;
  }
  auto noSurfaceList = parsePupilMessage("surfaces.screen", gazePayload(0.1, 0.1, 0.9, 1.0));
  ASSERT_FALSE(noSurfaceList);
  EXPECT_NE(noSurfaceList.error().message.find("gaze_on_surfaces"), std::string::npos);
}

TEST(PupilDevice, StreamsGazeFlipsYAndThresholdsConfidence) {
  FakePupil fake;
  fake.makeMessage = [](int i, int) -> std::vector<std::string> {
    const double confidence = i % 5 == 0 ? 0.3 : 0.9;
    return {"gaze.3d.01.", gazePayload(0.001 * (i % 900), 0.25, confidence, 50.0 + 0.004 * i)};
  };
  fake.start();
  PupilDevice device(settingsFor(fake.remotePort));
  FrameLoop loop(device);
  ASSERT_TRUE(loop.runUntil([](const auto& s) { return s.size() >= 100; }, 5.0));
  for (const auto& s : loop.samples) {
    const double index = s.positionPx.x / 1280.0 / 0.001;
    ASSERT_NEAR(index, std::round(index), 1e-6);
    EXPECT_NEAR(s.positionPx.y, 0.75 * 720.0, 1e-9);  // bottom-left origin flipped
    EXPECT_EQ(s.valid, int(std::round(index)) % 5 != 0);
    EXPECT_EQ(s.source, GazeSource::pupil);
  }
  for (size_t i = 1; i < loop.samples.size(); ++i)
    EXPECT_GE(loop.samples[i].timeSec, loop.samples[i - 1].timeSec);
  EXPECT_EQ(device.stats().malformed, 0u);
  std::printf("pupil gaze: %zu samples, longest poll %.3f ms over %d polls\n", loop.samples.size(),
              loop.longestPollMs, loop.polls);
}

TEST(PupilDevice, SurfaceTopicAndMalformedMessagesAreCountedNotFatal) {
  FakePupil fake;
  fake.makeMessage = [](int i, int) -> std::vector<std::string> {
    switch (i % 6) {
      case 1: return {"surfaces.screen", "\xc1 not msgpack"};
      case 2: return {"surfaces.screen"};                                // one frame only
      case 3: return {"surfaces.screen", std::string(2 << 20, '\x90')};  // oversized
      case 4: return {"surfaces.other", surfacePayload(0.9, 0.9, 1.0)};  // not subscribed
      default: return {"surfaces.screen", surfacePayload(0.5, 0.5, 0.004 * i)};
    }
  };
  fake.start();
  PupilDevice device(settingsFor(fake.remotePort, "screen"));
  EXPECT_EQ(device.topic(), "surfaces.screen");
  FrameLoop loop(device);
  ASSERT_TRUE(loop.runUntil(
      [&](const auto& s) { return s.size() >= 40 && device.stats().malformed >= 9; }, 5.0));
  for (const auto& s : loop.samples) {
    EXPECT_TRUE(std::abs(s.positionPx.x - 640.0) < 1e-9 || std::abs(s.positionPx.x - 640.64) < 1e-9)
        << s.positionPx.x;
    EXPECT_NEAR(s.positionPx.y, 360.0, 1e-9);
  }
  std::printf("pupil surface: %zu samples, %llu malformed, longest poll %.3f ms over %d polls\n",
              loop.samples.size(), static_cast<unsigned long long>(device.stats().malformed),
              loop.longestPollMs, loop.polls);
}

TEST(PupilDevice, RetriesWhenPupilRemoteDoesNotAnswer) {
  FakePupil fake;
  fake.ignoreRequests = 2;
  fake.makeMessage = [](int i, int) -> std::vector<std::string> {
    return {"gaze.2d.0.", gazePayload(0.5, 0.5, 1.0, 0.004 * i)};
  };
  fake.start();
  PupilDevice device(settingsFor(fake.remotePort));
  FrameLoop loop(device);
  ASSERT_TRUE(loop.runUntil([](const auto& s) { return s.size() >= 20; }, 8.0));
  EXPECT_GE(fake.requestsSeen.load(), 3);
  EXPECT_GE(device.stats().reconnects, 2u);
  std::printf("pupil remote silent twice: %d requests, longest poll %.3f ms over %d polls\n",
              fake.requestsSeen.load(), loop.longestPollMs, loop.polls);
}

TEST(PupilDevice, FindsARestartedPublisherOnItsNewPort) {
  FakePupil fake;
  fake.makeMessage = [](int i, int generation) -> std::vector<std::string> {
    return {"gaze.3d.01.", gazePayload(0.5, generation == 0 ? 0.25 : 0.75, 1.0, 0.004 * i)};
  };
  fake.start();
  PupilDevice device(settingsFor(fake.remotePort));
  FrameLoop loop(device);
  const auto count = [](const std::vector<GazeSample>& s, double y) {
    return std::count_if(s.begin(), s.end(),
                         [&](const GazeSample& g) { return std::abs(g.positionPx.y - y) < 1e-9; });
  };
  ASSERT_TRUE(loop.runUntil([&](const auto& s) { return count(s, 540.0) >= 20; }, 5.0));
  fake.restartPublisher = true;
  ASSERT_TRUE(loop.runUntil([&](const auto& s) { return count(s, 180.0) >= 20; }, 8.0))
      << "no gaze from the restarted publisher";
  EXPECT_GE(device.stats().reconnects, 1u);
  std::printf("pupil restart: %llu reconnects, longest poll %.3f ms over %d polls\n",
              static_cast<unsigned long long>(device.stats().reconnects), loop.longestPollMs,
              loop.polls);
}

}  // namespace
}  // namespace fovea::gaze
