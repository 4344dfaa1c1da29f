#pragma once
// Per-pass timing with two modes behind one interface.
//  - gpuQueries: GL_TIME_ELAPSED queries, kept in a ring of frames so that
//    reading a result never stalls the frame being recorded; a frame's times
//    appear once the GPU has finished it (usually one or two frames later).
//  - fenced: glFinish before and after each pass with the steady clock
//    around it. Needed on software rasterisers (Mesa llvmpipe), where the
//    work happens at flush time and timer queries miss most of the cost.
//    It serialises the frame, so it measures passes, not overlap.
// Every reported figure carries the mode that produced it.
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/context.hpp"
#include "engine/gpu/gl.hpp"

namespace fovea::gpu {

enum class TimingMode { gpuQueries, fenced };
const char* timingModeName(TimingMode mode);
// fenced on software rasterisers, queries elsewhere; `forced` overrides.
TimingMode chooseTimingMode(const ContextInfo& info, std::optional<TimingMode> forced = {});

struct PassTiming {
  std::string name;
  double milliseconds = 0.0;
  // The pass's kind (graph::PassKind as a number; the timer does not read
  // it): figures are summed by kind, so renaming a pass cannot drop it.
  std::uint32_t kind = 0;
};

struct FrameTimings {
  TimingMode mode = TimingMode::fenced;
  std::uint64_t frame = 0;  // which frame these times belong to
  std::vector<PassTiming> passes;
  double totalMs() const;
  std::optional<double> passMs(const std::string& name) const;
};

class PassTimer {
 public:
  explicit PassTimer(TimingMode mode);
  ~PassTimer();
  PassTimer(const PassTimer&) = delete;
  PassTimer& operator=(const PassTimer&) = delete;

  TimingMode mode() const { return mode_; }
  void beginFrame();
  void beginPass(const std::string& name, std::uint32_t kind = 0);
  void endPass();
  void endFrame();
  // The most recent frame whose times are complete (empty until one is).
  const FrameTimings& latest() const { return latest_; }
  // Every frame completed since the last call, oldest first (latest() alone
  // skips frames when two complete at once). At most `finishedKept` are
  // kept for a caller that never takes them.
  std::vector<FrameTimings> takeFinished();
  // Waits for the frames still in flight (GPU queries) and completes them,
  // so that a run's last frames are timed too; fenced mode has none.
  void finish();

 private:
  static constexpr int ringSize = 3;
  static constexpr std::size_t finishedKept = 64;
  struct QueryFrame {
    std::uint64_t frame = 0;
    std::vector<std::string> names;
    std::vector<std::uint32_t> kinds;
    std::vector<GLuint> queries;  // grown on demand, reused across frames
    bool pending = false;
  };
  void collect(QueryFrame& slot, bool wait);
  void publish(FrameTimings timings);

  TimingMode mode_;
  std::uint64_t frame_ = 0;
  std::array<QueryFrame, ringSize> ring_;
  FrameTimings recording_;  // fenced mode: the frame being measured
  double passStartSec_ = 0.0;
  FrameTimings latest_;
  std::deque<FrameTimings> finished_;
};

// Which frames a figure comes from, 1 being the first frame an executor ran:
// "frame 3 (after 2 warm-up)", "median of frames 3–7 (after 2 warm-up)",
// "median of frames 3, 5, 6 (after 2 warm-up)"; "no frame timed" for none.
std::string describeTimedFrames(const std::vector<std::uint64_t>& frames, std::uint64_t warmup);

// Per pass, the median of its times over `frames` (passes in the first
// frame's order; a pass missing from a frame is left out of that median);
// `frame` is the last one's.
FrameTimings medianTimings(const std::vector<FrameTimings>& frames);

}  // namespace fovea::gpu
