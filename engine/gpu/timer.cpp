#include "engine/gpu/timer.hpp"

#include <cassert>
#include <map>

#include "engine/core/clock.hpp"
#include "engine/core/median.hpp"
#include "engine/core/result.hpp"
#include "engine/gpu/debug.hpp"

namespace fovea::gpu {

const char* timingModeName(TimingMode mode) {
  return mode == TimingMode::gpuQueries ? "GPU timer queries" : "fenced (glFinish + steady clock)";
}

TimingMode chooseTimingMode(const ContextInfo& info, std::optional<TimingMode> forced) {
  if (forced) return *forced;
  return info.softwareRenderer ? TimingMode::fenced : TimingMode::gpuQueries;
}

double FrameTimings::totalMs() const {
  double total = 0.0;
  for (const auto& pass : passes) total += pass.milliseconds;
  return total;
}

std::optional<double> FrameTimings::passMs(const std::string& name) const {
  for (const auto& pass : passes)
    if (pass.name == name) return pass.milliseconds;
  return std::nullopt;
}

PassTimer::PassTimer(TimingMode mode) : mode_(mode) { latest_.mode = mode; }

PassTimer::~PassTimer() {
  for (auto& slot : ring_)
    if (!slot.queries.empty())
      glDeleteQueries(static_cast<GLsizei>(slot.queries.size()), slot.queries.data());
}

void PassTimer::beginFrame() {
  ++frame_;
  if (mode_ == TimingMode::fenced) {
    recording_ = FrameTimings{mode_, frame_, {}};
    return;
  }
  QueryFrame& slot = ring_[frame_ % ringSize];
  // The slot last held frame_ - ringSize; by now its results are normally
  // ready. If not, waiting here is the only way to reuse its queries.
  if (slot.pending) collect(slot, /*wait=*/true);
  slot.frame = frame_;
  slot.names.clear();
  slot.kinds.clear();
}

void PassTimer::beginPass(const std::string& name, std::uint32_t kind) {
  if (mode_ == TimingMode::fenced) {
    glFinish();  // what came before is not this pass's cost
    passStartSec_ = core::steadySeconds();
    recording_.passes.push_back({name, 0.0, kind});
    return;
  }
  QueryFrame& slot = ring_[frame_ % ringSize];
  if (slot.names.size() == slot.queries.size()) {
    GLuint query = 0;
    glCreateQueries(GL_TIME_ELAPSED, 1, &query);
    labelObject(GL_QUERY, query,
                core::concat("timer query ", frame_ % ringSize, ".", slot.queries.size()));
    slot.queries.push_back(query);
  }
  glBeginQuery(GL_TIME_ELAPSED, slot.queries[slot.names.size()]);
  slot.names.push_back(name);
  slot.kinds.push_back(kind);
}

void PassTimer::endPass() {
  if (mode_ == TimingMode::fenced) {
    glFinish();
    assert(!recording_.passes.empty());
    recording_.passes.back().milliseconds = (core::steadySeconds() - passStartSec_) * 1000.0;
    return;
  }
  glEndQuery(GL_TIME_ELAPSED);
}

void PassTimer::endFrame() {
  if (mode_ == TimingMode::fenced) {
    publish(recording_);
    return;
  }
  ring_[frame_ % ringSize].pending = true;
  // Publish any older frame that has finished, without waiting.
  for (int age = ringSize - 1; age >= 1; --age) {
    if (frame_ < static_cast<std::uint64_t>(age)) continue;
    QueryFrame& slot = ring_[(frame_ - static_cast<std::uint64_t>(age)) % ringSize];
    if (slot.pending) collect(slot, /*wait=*/false);
  }
}

void PassTimer::collect(QueryFrame& slot, bool wait) {
  if (!wait && !slot.names.empty()) {
    GLint available = GL_FALSE;
    glGetQueryObjectiv(slot.queries[slot.names.size() - 1], GL_QUERY_RESULT_AVAILABLE, &available);
    if (available != GL_TRUE) return;
  }
  FrameTimings timings{TimingMode::gpuQueries, slot.frame, {}};
  for (size_t i = 0; i < slot.names.size(); ++i) {
    GLuint64 nanoseconds = 0;
    glGetQueryObjectui64v(slot.queries[i], GL_QUERY_RESULT, &nanoseconds);
    timings.passes.push_back(
        {slot.names[i], static_cast<double>(nanoseconds) * 1e-6, slot.kinds[i]});
  }
  slot.pending = false;
  publish(std::move(timings));
}

void PassTimer::publish(FrameTimings timings) {
  finished_.push_back(timings);
  if (finished_.size() > finishedKept) finished_.pop_front();
  if (timings.frame >= latest_.frame) latest_ = std::move(timings);
}

std::vector<FrameTimings> PassTimer::takeFinished() {
  std::vector<FrameTimings> taken(finished_.begin(), finished_.end());
  finished_.clear();
  return taken;
}

void PassTimer::finish() {
  if (mode_ == TimingMode::fenced) return;
  // Oldest first, so that frames are published in order.
  for (std::uint64_t age = ringSize - 1;; --age) {
    if (frame_ >= age) {
      QueryFrame& slot = ring_[(frame_ - age) % ringSize];
      if (slot.pending) collect(slot, /*wait=*/true);
    }
    if (age == 0) break;
  }
}

std::string describeTimedFrames(const std::vector<std::uint64_t>& frames, std::uint64_t warmup) {
  if (frames.empty()) return "no frame timed";
  const std::string after = core::concat(" (after ", warmup, " warm-up)");
  if (frames.size() == 1) return core::concat("frame ", frames[0], after);
  bool consecutive = true;
  for (std::size_t i = 1; i < frames.size(); ++i) consecutive &= frames[i] == frames[i - 1] + 1;
  if (consecutive)
    return core::concat("median of frames ", frames.front(), "–", frames.back(), after);
  std::string list;
  for (std::size_t i = 0; i < frames.size(); ++i) list += core::concat(i ? ", " : "", frames[i]);
  return core::concat("median of frames ", list, after);
}

FrameTimings medianTimings(const std::vector<FrameTimings>& frames) {
  FrameTimings result;
  if (frames.empty()) return result;
  result.mode = frames.back().mode;
  result.frame = frames.back().frame;
  for (const PassTiming& pass : frames.front().passes) {
    std::vector<double> values;
    for (const FrameTimings& f : frames)
      if (auto ms = f.passMs(pass.name)) values.push_back(*ms);
    result.passes.push_back({pass.name, core::median(std::move(values)), pass.kind});
  }
  return result;
}

}  // namespace fovea::gpu
