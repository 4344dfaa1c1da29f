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
#include <functional>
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

// A fake tracker, the real client of its protocol (made by `makeDevice`
// with the rig's clock) and a GazeTracker over it, in the frame loop.
template <class Peer>
struct TrackerRig {
  using MakeDevice = std::function<std::unique_ptr<StreamingGazeDevice>(Peer&, Clock)>;
  TrackerRig(std::unique_ptr<Peer> fake, const MakeDevice& makeDevice, std::size_t cap)
      : peer(std::move(fake)), bufferCap(cap) {
    auto owned = makeDevice(*peer, rig.clock());
    device = owned.get();
    tracker = std::make_unique<GazeTracker>(std::move(owned), display);
    rig.attach(*tracker, *device);
  }
  // 60 Hz frames in which the fake tracker just does its job.
  void frames(int count) {
    for (int i = 0; i < count; ++i) rig.frame([&](double now) { return peer->step(now); });
  }
  void coast(double seconds) {
    for (double t = 0.0; t < seconds - 1e-9; t += kCoastStepSec)
      rig.frame([&](double now) { return peer->step(now); }, kCoastStepSec);
  }
  // 0.5 s of gaze; `inject()` after the tracker's step in the next frame;
  // `faultSec` of the fault (60 Hz frames for its first 0.5 s and its last
  // 0.1 s, coasting between; or, `inWallTime`, 60 Hz frames that last their
  // 1/60 s of wall time too); `recover(now)` before the tracker's step in
  // the frame after; 0.5 s more.
  template <class Inject, class Recover>
  FaultTimeline run(Inject&& inject, double faultSec, Recover&& recover, bool inWallTime = false) {
    FaultTimeline t;
    frames(30);
    t.faultFrame = rig.frameCount();
    rig.frame([&](double now) {
      const auto sent = peer->step(now);
      inject();
      return sent;
    });
    if (inWallTime) {
      rig.setRealTime(true);
      frames(int(std::lround(faultSec / kFrameSec)) - 1);
      rig.setRealTime(false);
    } else {
      frames(29);
      if (faultSec > 0.5 + 1e-9) {
        coast(faultSec - 0.6);
        frames(6);
      }
    }
    t.recoveryFrame = rig.frameCount();
    rig.frame([&](double now) {
      recover(now);
      return peer->step(now);
    });
    frames(29);
    return t;
  }
  void check(const char* name, const FaultTimeline& t, bool lossIsSilent, glm::dvec2 beforePx,
             glm::dvec2 afterPx) {
    checkFault(name, rig, t, lossIsSilent, beforePx, afterPx, rig.takeLongestPollMs(),
               device->stats(), bufferCap);
  }
  FaultRig rig;
  std::unique_ptr<Peer> peer;
  StreamingGazeDevice* device = nullptr;
  std::unique_ptr<GazeTracker> tracker;
  std::size_t bufferCap;  // what the device may hold of unfinished input
};

// Open Gaze: 1280 x 720 screen fractions (0.25, 0.25) before, (0.75, 0.5) after.
constexpr glm::dvec2 kOpenGazeBefore{320.0, 180.0}, kOpenGazeAfter{960.0, 360.0};
using OpenGazeRig = TrackerRig<testing::SteppedOpenGazePeer>;

std::unique_ptr<OpenGazeRig> openGazeRig(bool refusing = false) {
  const OpenGazeSettings defaults;
  return std::make_unique<OpenGazeRig>(
      std::make_unique<testing::SteppedOpenGazePeer>(refusing),
      [](testing::SteppedOpenGazePeer& peer, Clock clock) {
        OpenGazeSettings settings;
        settings.port = peer.port();
        settings.screenPx = display.renderPx;
        settings.clock = std::move(clock);
        settings.waitSlice = testing::kTestWaitSlice;
        settings.queueCapacity = 256;
        return std::make_unique<OpenGazeDevice>(settings);
      },
      defaults.maxLineBytes);
}

TEST(TrackerFaults, OpenGazeKilledMidRecord) {
  auto r = openGazeRig();
  auto& peer = *r->peer;
  const FaultTimeline t = r->run([&] { peer.killMidRecord(); }, 0.5,  // the port refuses meanwhile
                                 [&](double now) {
                                   peer.lookAt(0.75, 0.5);
                                   peer.listen(now, /*clockRestarts=*/true);
                                 });
  r->check("opengaze killed mid-record", t, false, kOpenGazeBefore, kOpenGazeAfter);
}

TEST(TrackerFaults, OpenGazeStallsWithTheConnectionOpen) {
  auto r = openGazeRig();
  auto& peer = *r->peer;
  // 2 s without a byte; the client gives up on the connection after 1 s.
  const FaultTimeline t = r->run([&] { peer.stall(true); }, 2.0,
                                 [&](double) {
                                   peer.stall(false);
                                   peer.lookAt(0.75, 0.5);
                                 });
  r->check("opengaze stalled 2 s", t, true, kOpenGazeBefore, kOpenGazeAfter);
}

TEST(TrackerFaults, OpenGazeFloodsGarbageAtFullSocketSpeed) {
  auto r = openGazeRig();
  auto& peer = *r->peer;
  double floodStart = 0.0, floodWallSec = 0.0;
  // 2 s of garbage in wall time too: the client must keep up with it.
  const FaultTimeline t = r->run(
      [&] {
        peer.startFlood();
        floodStart = core::steadySeconds();
      },
      2.0,
      [&](double) {
        peer.stopFlood();
        floodWallSec = core::steadySeconds() - floodStart;
        peer.lookAt(0.75, 0.5);
      },
      /*inWallTime=*/true);
  const GazeDeviceStats stats = r->device->stats();
  EXPECT_GT(stats.malformed, 100u);
  EXPECT_TRUE(stats.connected) << "garbage is not a reason to hang up";
  std::printf("opengaze flood: %.1f MB of garbage in %.2f s of wall time\n",
              double(peer.floodBytes()) / 1e6, floodWallSec);
  r->check("opengaze garbage flood 2 s", t, true, kOpenGazeBefore, kOpenGazeAfter);
}

TEST(TrackerFaults, OpenGazeClockJumpsBackwards) {
  auto r = openGazeRig();
  r->frames(30);
  const int jumpFrame = r->rig.frameCount();
  r->peer->jumpClockBack(100.0);  // a tracker that reset its clock
  r->frames(30);
  r->peer->jumpClockBack(0.05);  // and one that stepped back a little (a clock correction)
  r->frames(30);
  // No loss at all: every frame keeps the tracker's gaze and the narrow fovea.
  for (int i = jumpFrame; i < r->rig.frameCount(); ++i) {
    const FrameRecord& f = r->rig.frames()[size_t(i)];
    EXPECT_TRUE(showsGazeAt(kOpenGazeBefore)(f)) << "frame " << i;
    EXPECT_FALSE(inFallback(f)) << "frame " << i;
    EXPECT_GT(f.samples, 0u) << "frame " << i;
  }
  const GazeTrackerStats stats = r->tracker->stats();
  EXPECT_EQ(stats.filter.rejectedSamples, 0u) << "samples mapped before ones already seen";
  EXPECT_EQ(stats.filter.losses, 0u);
  std::printf(
      "opengaze clock back 100 s and 50 ms: %llu samples, 0 rejected, 0 losses, longest update "
      "%.3f ms\n",
      static_cast<unsigned long long>(stats.filter.samples), r->rig.takeLongestPollMs());
}

TEST(TrackerFaults, OpenGazePortRefusesThenAccepts10sLater) {
  auto r = openGazeRig(/*refusing=*/true);
  r->frames(30);  // 10 s of refused connections
  r->coast(9.0);
  r->frames(30);
  for (const FrameRecord& f : r->rig.frames()) {
    ASSERT_TRUE(inFallback(f));
    ASSERT_FALSE(f.gaze.valid);
  }
  const int recoveryFrame = r->rig.frameCount();
  r->rig.frame([&](double now) {
    r->peer->lookAt(0.75, 0.5);
    r->peer->listen(now, /*clockRestarts=*/false);
    return r->peer->step(now);
  });
  r->frames(30);
  const auto& frames = r->rig.frames();
  const int resumedFrame = r->rig.firstFrame(recoveryFrame, showsGazeAt(kOpenGazeAfter));
  ASSERT_GE(resumedFrame, 0);
  const double resumeMs =
      1000.0 * (frames[size_t(resumedFrame)].timeSec - frames[size_t(recoveryFrame)].timeSec);
  EXPECT_LE(resumeMs, 100.0 + 1e-6);
  const GazeDeviceStats stats = r->device->stats();
  std::printf(
      "opengaze port refusing 10 s: %llu attempts, gaze %d frame(s) = %.1f ms after the port "
      "accepts, longest update %.3f ms\n",
      static_cast<unsigned long long>(stats.reconnects), resumedFrame - recoveryFrame, resumeMs,
      r->rig.takeLongestPollMs());
}

// Pupil: norm_pos has +y up, so (0.25, 0.25) is (320, 540) and (0.75, 0.5) is (960, 360).
constexpr glm::dvec2 kPupilBefore{320.0, 540.0}, kPupilAfter{960.0, 360.0};
using PupilRig = TrackerRig<testing::SteppedPupilPeer>;

std::unique_ptr<PupilRig> pupilRig() {
  const PupilSettings defaults;
  return std::make_unique<PupilRig>(
      std::make_unique<testing::SteppedPupilPeer>(),
      [](testing::SteppedPupilPeer& peer, Clock clock) {
        PupilSettings settings;
        settings.port = peer.remotePort();
        settings.screenPx = display.renderPx;
        settings.clock = std::move(clock);
        settings.waitSlice = testing::kTestWaitSlice;
        settings.queueCapacity = 256;
        return std::make_unique<PupilDevice>(settings);
      },
      std::size_t(defaults.maxMessageBytes));
}

TEST(TrackerFaults, PupilKilled) {
  auto r = pupilRig();
  auto& peer = *r->peer;
  // Pupil Capture takes seconds to start again; ZeroMQ does not say that the
  // publisher went away, so the client finds out by the 1 s stall timeout.
  const FaultTimeline t = r->run([&] { peer.kill(); }, 2.0,
                                 [&](double now) {
                                   peer.lookAt(0.75, 0.5);
                                   peer.restart(now);
                                 });
  r->check("pupil killed 2 s", t, true, kPupilBefore, kPupilAfter);
}

TEST(TrackerFaults, PupilStallsWithItsSocketsOpen) {
  auto r = pupilRig();
  auto& peer = *r->peer;
  const FaultTimeline t = r->run([&] { peer.stall(true); }, 2.0,
                                 [&](double) {
                                   peer.stall(false);
                                   peer.lookAt(0.75, 0.5);
                                 });
  r->check("pupil stalled 2 s", t, true, kPupilBefore, kPupilAfter);
}

}  // namespace
}  // namespace fovea::gaze
