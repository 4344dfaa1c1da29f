// Tracker faults, injected (issue 18): the real Open Gaze and Pupil clients
// and the GazeTracker against stepped fake trackers on loopback, on an
// injected clock (tests/unit/gaze/fault_rig.hpp). For each fault: the frame's
// update never waits on the tracker (its longest call is printed, never
// asserted), what the input can pin in memory stays under its cap, the
// renderer's gaze is in the fallback within one frame of the loss, and the
// tracker's gaze is back within 100 ms of its recovery, counted in frames of
// the injected clock.
//
// "The loss" is the moment the client can know the gaze is gone: at once when
// the connection closes; when the stream has been silent for the filter's
// maxSilenceSec when it just stops (a tracker keeps sending invalid samples
// through a blink, so silence is a fault, not an eye).
#include <cmath>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "engine/gaze/opengaze_device.hpp"
#include "engine/gaze/pupil_device.hpp"
#include "tests/unit/gaze/fault_rig.hpp"
#include "tests/unit/gaze/stepped_opengaze_peer.hpp"
#include "tests/unit/gaze/stepped_pupil_peer.hpp"

namespace fovea::gaze {
namespace {

using testing::FaultRig;
using testing::FrameRecord;
using testing::kFrameSec;

const foveation::DisplayGeometry display = foveation::DisplayGeometry::paper();
const double maxSilenceSec = GazeFilterSettings{}.maxSilenceSec;

bool inFallback(const FrameRecord& f) { return f.gaze.adjustment.inFallback(); }

// The gaze reaching the renderer is the tracker's, at `px`.
auto showsGazeAt(glm::dvec2 px) {
  return [px](const FrameRecord& f) {
    return f.gaze.valid && std::abs(f.gaze.positionPx.x - px.x) < 1e-6 &&
           std::abs(f.gaze.positionPx.y - px.y) < 1e-6;
  };
}

// What one fault did, in frames of the injected clock.
struct FaultTimeline {
  int faultFrame = -1;     // the frame in which the fault was injected
  int recoveryFrame = -1;  // the frame in which the tracker was well again
};

// Long quiet spells (a tracker away for seconds) pass in steps of 0.1 s,
// so 10 s of them cost little wall time: every deadline of the clients
// (backoff <= 50 ms, stall and request timeouts 1 s) still falls in a step,
// which is all the frames in between would show. The frames around a loss
// and a recovery are 60 Hz frames.
constexpr double kCoastStepSec = 0.1;

// The checks every fault shares; prints the figures.
void checkFault(const char* name, const FaultRig& rig, const FaultTimeline& t, bool lossIsSilent,
                glm::dvec2 beforePx, glm::dvec2 afterPx, double longestPollMs,
                const GazeDeviceStats& stats, std::size_t bufferCap) {
  const auto& frames = rig.frames();
  ASSERT_GE(t.faultFrame, 1);
  const FrameRecord& before = frames[size_t(t.faultFrame - 1)];
  EXPECT_TRUE(showsGazeAt(beforePx)(before)) << name << ": no tracker gaze before the fault";
  EXPECT_FALSE(inFallback(before)) << name;

  // The loss: the frame the client can know it. A silent stream is known
  // lost once its newest sample is older than maxSilenceSec.
  int lossFrame = t.faultFrame;
  if (lossIsSilent) {
    double newest = -1.0;
    for (int i = 0; i <= t.faultFrame; ++i)
      newest = std::max(newest, frames[size_t(i)].newestSampleSec);
    lossFrame = rig.firstFrame(
        t.faultFrame, [&](const FrameRecord& f) { return f.timeSec - newest > maxSilenceSec; });
  }
  const int fallbackFrame = rig.firstFrame(t.faultFrame, inFallback);
  ASSERT_GE(lossFrame, 0) << name;
  ASSERT_GE(fallbackFrame, 0) << name << ": never fell back";
  EXPECT_LE(fallbackFrame, lossFrame + 1)
      << name << ": fallback later than one frame after the loss";
  for (int i = fallbackFrame; i < t.recoveryFrame; ++i)
    EXPECT_TRUE(inFallback(frames[size_t(i)])) << name << ": left the fallback at frame " << i;

  const int resumedFrame = rig.firstFrame(t.recoveryFrame, showsGazeAt(afterPx));
  ASSERT_GE(resumedFrame, 0) << name << ": the gaze never came back";
  const double resumeMs =
      1000.0 * (frames[size_t(resumedFrame)].timeSec - frames[size_t(t.recoveryFrame)].timeSec);
  std::size_t samplesToResume = 0;
  for (int i = t.recoveryFrame; i <= resumedFrame; ++i)
    samplesToResume += frames[size_t(i)].samples;
  EXPECT_LE(resumeMs, 100.0 + 1e-6) << name;
  // The fovea narrows again once a fixation has lasted returnAfterSec (hysteresis).
  const int narrowFrame =
      rig.firstFrame(resumedFrame, [](const FrameRecord& f) { return !inFallback(f); });
  ASSERT_GE(narrowFrame, 0) << name;

  EXPECT_LE(stats.peakBufferedBytes, bufferCap) << name;
  std::size_t largestPoll = 0;
  for (const FrameRecord& f : frames) largestPoll = std::max(largestPoll, f.samples);
  EXPECT_LE(largestPoll, stats.queueCapacity) << name;

  std::printf(
      "%s: fallback %d frame(s) after the fault (%.0f ms; loss known at +%d frames), gaze back "
      "%d frame(s) = %.1f ms after recovery (%zu samples), fovea narrow again at +%.0f ms; "
      "longest update %.3f ms; peak buffered %zu of %zu B; %llu samples, %llu malformed, "
      "%llu dropped, %llu reconnects; %d settle timeouts\n",
      name, fallbackFrame - t.faultFrame, 1000.0 * (fallbackFrame - t.faultFrame) * kFrameSec,
      lossFrame - t.faultFrame, resumedFrame - t.recoveryFrame, resumeMs, samplesToResume,
      1000.0 * (narrowFrame - t.recoveryFrame) * kFrameSec, longestPollMs, stats.peakBufferedBytes,
      bufferCap, static_cast<unsigned long long>(stats.received),
      static_cast<unsigned long long>(stats.malformed),
      static_cast<unsigned long long>(stats.dropped),
      static_cast<unsigned long long>(stats.reconnects), rig.settleTimeouts());
}

// Open Gaze: 1280 x 720 screen fractions (0.25, 0.25) before, (0.75, 0.5) after.
constexpr glm::dvec2 kOpenGazeBefore{320.0, 180.0}, kOpenGazeAfter{960.0, 360.0};

struct OpenGazeRig {
  explicit OpenGazeRig(bool refusing = false) : peer(refusing) {
    OpenGazeSettings settings;
    settings.port = peer.port();
    settings.screenPx = display.renderPx;
    settings.clock = rig.clock();
    settings.waitSlice = testing::kTestWaitSlice;
    settings.queueCapacity = 256;
    auto owned = std::make_unique<OpenGazeDevice>(settings);
    device = owned.get();
    tracker = std::make_unique<GazeTracker>(std::move(owned), display);
    rig.attach(*tracker, *device);
    maxLineBytes = settings.maxLineBytes;
  }
  const FrameRecord& frame() {
    return rig.frame([&](double now) { return peer.step(now); });
  }
  void frames(int count) {
    for (int i = 0; i < count; ++i) frame();
  }
  void coast(double seconds) {
    for (double t = 0.0; t < seconds - 1e-9; t += kCoastStepSec)
      rig.frame([&](double now) { return peer.step(now); }, kCoastStepSec);
  }
  FaultRig rig;
  testing::SteppedOpenGazePeer peer;
  OpenGazeDevice* device = nullptr;
  std::unique_ptr<GazeTracker> tracker;
  std::size_t maxLineBytes = 0;
};

TEST(TrackerFaults, OpenGazeKilledMidRecord) {
  OpenGazeRig r;
  r.frames(30);
  FaultTimeline t;
  t.faultFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    const auto sent = r.peer.step(now);
    r.peer.killMidRecord();
    return sent;
  });
  r.frames(29);  // dead: the port refuses for 0.5 s
  r.peer.lookAt(0.75, 0.5);
  t.recoveryFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    r.peer.listen(now, /*clockRestarts=*/true);
    return r.peer.step(now);
  });
  r.frames(30);
  checkFault("opengaze killed mid-record", r.rig, t, false, kOpenGazeBefore, kOpenGazeAfter,
             r.rig.takeLongestPollMs(), r.device->stats(), r.maxLineBytes);
}

TEST(TrackerFaults, OpenGazeStallsWithTheConnectionOpen) {
  OpenGazeRig r;
  r.frames(30);
  FaultTimeline t;
  t.faultFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    const auto sent = r.peer.step(now);
    r.peer.stall(true);
    return sent;
  });
  r.frames(29);  // 2 s without a byte; the client gives up on the connection after 1 s
  r.coast(1.4);
  r.frames(6);
  r.peer.stall(false);
  r.peer.lookAt(0.75, 0.5);
  t.recoveryFrame = r.rig.frameCount();
  r.frames(30);
  checkFault("opengaze stalled 2 s", r.rig, t, true, kOpenGazeBefore, kOpenGazeAfter,
             r.rig.takeLongestPollMs(), r.device->stats(), r.maxLineBytes);
}

TEST(TrackerFaults, OpenGazeFloodsGarbageAtFullSocketSpeed) {
  OpenGazeRig r;
  r.frames(30);
  FaultTimeline t;
  t.faultFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    const auto sent = r.peer.step(now);
    r.peer.startFlood();
    return sent;
  });
  const double floodStart = core::steadySeconds();
  r.rig.setRealTime(true);
  r.frames(119);  // 2 s of garbage, in wall time too: the client must keep up with it
  r.rig.setRealTime(false);
  r.peer.stopFlood();
  const double floodWallSec = core::steadySeconds() - floodStart;
  r.peer.lookAt(0.75, 0.5);
  t.recoveryFrame = r.rig.frameCount();
  r.frames(30);
  const GazeDeviceStats stats = r.device->stats();
  EXPECT_GT(stats.malformed, 100u);
  EXPECT_TRUE(stats.connected) << "garbage is not a reason to hang up";
  std::printf("opengaze flood: %.1f MB of garbage in %.2f s of wall time\n",
              double(r.peer.floodBytes()) / 1e6, floodWallSec);
  checkFault("opengaze garbage flood 2 s", r.rig, t, true, kOpenGazeBefore, kOpenGazeAfter,
             r.rig.takeLongestPollMs(), stats, r.maxLineBytes);
}

TEST(TrackerFaults, OpenGazeClockJumpsBackwards) {
  OpenGazeRig r;
  r.frames(30);
  const int jumpFrame = r.rig.frameCount();
  r.peer.jumpClockBack(100.0);  // a tracker that reset its clock
  r.frames(30);
  r.peer.jumpClockBack(0.05);  // and one that stepped back a little (a clock correction)
  r.frames(30);
  // No loss at all: every frame keeps the tracker's gaze and the narrow fovea.
  for (int i = jumpFrame; i < r.rig.frameCount(); ++i) {
    const FrameRecord& f = r.rig.frames()[size_t(i)];
    EXPECT_TRUE(showsGazeAt(kOpenGazeBefore)(f)) << "frame " << i;
    EXPECT_FALSE(inFallback(f)) << "frame " << i;
    EXPECT_GT(f.samples, 0u) << "frame " << i;
  }
  const GazeTrackerStats stats = r.tracker->stats();
  EXPECT_EQ(stats.filter.rejectedSamples, 0u) << "samples mapped before ones already seen";
  EXPECT_EQ(stats.filter.losses, 0u);
  std::printf(
      "opengaze clock back 100 s and 50 ms: %llu samples, 0 rejected, 0 losses, longest update "
      "%.3f ms\n",
      static_cast<unsigned long long>(stats.filter.samples), r.rig.takeLongestPollMs());
}

TEST(TrackerFaults, OpenGazePortRefusesThenAccepts10sLater) {
  OpenGazeRig r(/*refusing=*/true);
  r.frames(30);  // 10 s of refused connections
  r.coast(9.0);
  r.frames(30);
  for (const FrameRecord& f : r.rig.frames()) {
    ASSERT_TRUE(inFallback(f));
    ASSERT_FALSE(f.gaze.valid);
  }
  r.peer.lookAt(0.75, 0.5);
  const int recoveryFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    r.peer.listen(now, /*clockRestarts=*/false);
    return r.peer.step(now);
  });
  r.frames(30);
  const auto& frames = r.rig.frames();
  const int resumedFrame = r.rig.firstFrame(recoveryFrame, showsGazeAt(kOpenGazeAfter));
  ASSERT_GE(resumedFrame, 0);
  const double resumeMs =
      1000.0 * (frames[size_t(resumedFrame)].timeSec - frames[size_t(recoveryFrame)].timeSec);
  EXPECT_LE(resumeMs, 100.0 + 1e-6);
  const GazeDeviceStats stats = r.device->stats();
  std::printf(
      "opengaze port refusing 10 s: %llu attempts, gaze %d frame(s) = %.1f ms after the port "
      "accepts, longest update %.3f ms\n",
      static_cast<unsigned long long>(stats.reconnects), resumedFrame - recoveryFrame, resumeMs,
      r.rig.takeLongestPollMs());
}

// Pupil: norm_pos has +y up, so (0.25, 0.25) is (320, 540) and (0.75, 0.5) is (960, 360).
constexpr glm::dvec2 kPupilBefore{320.0, 540.0}, kPupilAfter{960.0, 360.0};

struct PupilRig {
  PupilRig() {
    PupilSettings settings;
    settings.port = peer.remotePort();
    settings.screenPx = display.renderPx;
    settings.clock = rig.clock();
    settings.waitSlice = testing::kTestWaitSlice;
    settings.queueCapacity = 256;
    auto owned = std::make_unique<PupilDevice>(settings);
    device = owned.get();
    tracker = std::make_unique<GazeTracker>(std::move(owned), display);
    rig.attach(*tracker, *device);
    maxMessageBytes = std::size_t(settings.maxMessageBytes);
  }
  void frames(int count) {
    for (int i = 0; i < count; ++i) rig.frame([&](double now) { return peer.step(now); });
  }
  void coast(double seconds) {
    for (double t = 0.0; t < seconds - 1e-9; t += kCoastStepSec)
      rig.frame([&](double now) { return peer.step(now); }, kCoastStepSec);
  }
  std::size_t maxMessageBytes = 0;
  FaultRig rig;
  testing::SteppedPupilPeer peer;
  PupilDevice* device = nullptr;
  std::unique_ptr<GazeTracker> tracker;
};

TEST(TrackerFaults, PupilKilled) {
  PupilRig r;
  r.frames(30);
  FaultTimeline t;
  t.faultFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    const auto sent = r.peer.step(now);
    r.peer.kill();
    return sent;
  });
  // Pupil Capture takes seconds to start again; ZeroMQ does not say that the
  // publisher went away, so the client finds out by the 1 s stall timeout.
  r.frames(29);
  r.coast(1.4);
  r.frames(6);
  r.peer.lookAt(0.75, 0.5);
  t.recoveryFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    r.peer.restart(now);
    return r.peer.step(now);
  });
  r.frames(30);
  checkFault("pupil killed 2 s", r.rig, t, true, kPupilBefore, kPupilAfter,
             r.rig.takeLongestPollMs(), r.device->stats(), r.maxMessageBytes);
}

TEST(TrackerFaults, PupilStallsWithItsSocketsOpen) {
  PupilRig r;
  r.frames(30);
  FaultTimeline t;
  t.faultFrame = r.rig.frameCount();
  r.rig.frame([&](double now) {
    const auto sent = r.peer.step(now);
    r.peer.stall(true);
    return sent;
  });
  r.frames(29);
  r.coast(1.4);
  r.frames(6);
  r.peer.stall(false);
  r.peer.lookAt(0.75, 0.5);
  t.recoveryFrame = r.rig.frameCount();
  r.frames(30);
  checkFault("pupil stalled 2 s", r.rig, t, true, kPupilBefore, kPupilAfter,
             r.rig.takeLongestPollMs(), r.device->stats(), r.maxMessageBytes);
}

}  // namespace
}  // namespace fovea::gaze
