#pragma once
// A 60 Hz frame loop on an injected clock around a GazeTracker whose device
// talks to a stepped fake tracker over real loopback sockets, for the fault
// tests (issue 18). Time is virtual: each frame moves the clock on by 1/60 s,
// lets the device's thread act on the new time (deadlines: stall, backoff,
// request timeouts), lets the fake tracker act (send, stall, die), lets the
// device read what was sent, and only then runs the frame's update. The
// waits in between are real and short (the device waits at most one slice
// of 1 ms at a time); they stand for the bytes' travel, so a recovery
// measured here in frames is the protocol's and the device's logic, not how
// busy this machine is. The poll itself is timed with the real clock.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "engine/core/clock.hpp"
#include "engine/gaze/gaze_tracker.hpp"
#include "engine/gaze/streaming_device.hpp"

namespace fovea::gaze::testing {

inline constexpr double kFrameSec = 1.0 / 60.0;
inline constexpr std::chrono::milliseconds kTestWaitSlice{1};

struct FrameRecord {
  double timeSec = 0.0;
  foveation::FoveaGaze gaze;
  std::size_t samples = 0;        // the samples this frame's poll returned
  double newestSampleSec = -1.0;  // of this frame's samples; -1 when there were none
};

class FaultRig {
 public:
  Clock clock() {
    return [this] { return nowSec_.load(); };
  }
  double now() const { return nowSec_.load(); }
  void attach(GazeTracker& tracker, StreamingGazeDevice& device) {
    tracker_ = &tracker;
    device_ = &device;
  }

  // One frame, `stepSec` after the last. `peerStep(now)` is the fake
  // tracker's turn; it returns how many samples it sent (in total, so far)
  // that the device should receive.
  template <class PeerStep>
  const FrameRecord& frame(PeerStep&& peerStep, double stepSec = kFrameSec) {
    const double wallStart = core::steadySeconds();
    nowSec_.store(nowSec_.load() + stepSec);
    settle(0);
    const std::uint64_t expected = peerStep(now());
    settle(expected);
    const core::Stopwatch poll;
    const foveation::FoveaGaze gaze = tracker_->update(now());
    longestPollMs_ = std::max(longestPollMs_, poll.elapsedMs());
    const auto& samples = tracker_->lastSamples();
    frames_.push_back(
        {now(), gaze, samples.size(), samples.empty() ? -1.0 : samples.back().timeSec});
    if (realTime_)  // the frame lasts its 1/60 s of wall time too
      std::this_thread::sleep_for(
          std::chrono::duration<double>(wallStart + kFrameSec - core::steadySeconds()));
    return frames_.back();
  }

  const std::vector<FrameRecord>& frames() const { return frames_; }
  // The longest update() (which is the device's poll plus the filter) since the last call.
  double takeLongestPollMs() { return std::exchange(longestPollMs_, 0.0); }
  int settleTimeouts() const { return settleTimeouts_; }
  // Frames that also last 1/60 s of wall time, for faults whose cost is
  // real time (a flood at full socket speed).
  void setRealTime(bool realTime) { realTime_ = realTime; }

  // The index of the first frame at or after `from` that satisfies `test`, or -1.
  template <class Test>
  int firstFrame(int from, Test&& test) const {
    for (int i = std::max(from, 0); i < int(frames_.size()); ++i)
      if (test(frames_[size_t(i)])) return i;
    return -1;
  }
  int frameCount() const { return int(frames_.size()); }

 private:
  // Until the device's thread has begun two waits since now (it woke, acted
  // on the clock and on what had arrived, and waits again) and has made at
  // least `expectedReceived` samples. Bounded, so a broken device fails the
  // test's checks instead of hanging it; timeouts are counted and printed.
  void settle(std::uint64_t expectedReceived) {
    const std::uint64_t start = device_->waitsBegun();
    const double deadline = core::steadySeconds() + 0.5;
    while (device_->waitsBegun() < start + 2 || device_->stats().received < expectedReceived) {
      if (core::steadySeconds() > deadline) {
        ++settleTimeouts_;
        return;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }

  std::atomic<double> nowSec_{0.0};
  GazeTracker* tracker_ = nullptr;
  StreamingGazeDevice* device_ = nullptr;
  std::vector<FrameRecord> frames_;
  double longestPollMs_ = 0.0;
  int settleTimeouts_ = 0;
  bool realTime_ = false;
};

}  // namespace fovea::gaze::testing
