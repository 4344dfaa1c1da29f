#pragma once
// The methods `fovea bench` compares on each view (docs/bench.md), for each
// AO estimator asked for (hemisphere SSAO, GTAO): full-frame at n = 2 … 64
// samples, and for each gaze GD-SSAO at Nmax = 32 with s = 1, 1.5, 2 and at
// s = 1 with Nmax = 8, 12, 16, 24. With either estimator also the methods
// beyond the paper (issue 16): "half", full-frame at half resolution (n = 4
// … 64), "multirate" at the gaze-s1 … s2 budgets and s = 1 with Nmax = 8,
// 16, and the temporal methods. A
// Variant is one method's settings and executor and, once its frames are
// rendered (bench_measurement), their times and its AO.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/context.hpp"
#include "engine/graph/executor.hpp"
#include "engine/image/metrics.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_results.hpp"

namespace fovea::tools::bench {

inline constexpr int kReferenceSamples = 32;  // the paper's full-frame reference

struct Variant {
  // full, half (full-frame at half resolution), gaze, multirate; the
  // temporal methods full-temporal, half-temporal, gaze-temporal,
  // multirate-temporal (the same with temporal accumulation)
  std::string method;
  passes::AoEstimator estimator = passes::AoEstimator::hemisphere;
  int samples = 0;
  double scale = 0.0;
  // Index into the view's gazes; -1 for full-frame SSAO, which no gaze
  // changes: it is rendered once per view and its rows repeat for each gaze.
  int gaze = -1;
  // A trace's gaze per frame (BenchGaze::path), or null for a fixed gaze.
  const std::vector<foveation::FoveaGaze>* path = nullptr;
  passes::DeferredFrameSettings settings;
  // One executor per variant: with GPU queries, times arrive frames later,
  // and a shared executor would mix variants.
  std::unique_ptr<graph::Executor> executor;
  // Temporal methods: the view's AO history, kept over the variant's frames
  // (settings.aoHistory points at it).
  std::unique_ptr<passes::AoHistory> history;
  // Each timed frame's passes (the executor's frame numbers: 1 is the first
  // warm-up frame), and from them the AO pass, the blur and the frame.
  std::vector<gpu::FrameTimings> timed;
  // Per timed frame: the estimator's pass (estimatorPassName), the blur, the
  // AO chain (passes::aoChainMs: AO input + estimator + blur) and the frame.
  std::vector<double> estimatorMs, blurMs, aoChainMs, frameMs;
  std::vector<double> frameCpuMs;  // process CPU time of the frame (llvmpipe's threads included)
  std::vector<float> ao;           // blurred, top row first
  std::vector<float>
      aoRaw;  // before the blur: bit-identical to full-32 (same estimator) in the white spot
  foveation::SampleBudget budget;
  // Full-frame methods: the whole-image errors against each reference, which
  // no gaze changes, computed once per view.
  std::array<image::ErrorMeasures, kReferenceNames.size()> global{};
  std::array<double, kReferenceNames.size()> bias{};  // mean of (AO − reference)
  // The perceptual errors (bench_jnd.hpp): for full-frame methods one per
  // gaze of the view, for GD-SSAO one, at its own gaze.
  std::vector<JndColumns> jnd;

  std::string label() const { return methodLabel(method, samples, scale, estimator); }
  // The executor frame numbers of `timed`, in order.
  std::vector<std::uint64_t> timedFrames() const;
  // Gaze-dependent at Nmax = 32, s = 1, either estimator: its white spot
  // (which depends on the foveation only) is where the full-frame rows'
  // foveated errors are measured.
  bool isGazeS1() const { return method == "gaze" && samples == kReferenceSamples && scale == 1.0; }
  // GD-SSAO as the paper runs it: the hemisphere estimator's gaze-s1.
  bool isPaperGaze() const { return isGazeS1() && estimator == passes::AoEstimator::hemisphere; }
  // The full-frame method of `estimator` with n samples.
  bool isFull(passes::AoEstimator e, int n) const {
    return method == "full" && estimator == e && samples == n;
  }
};

// The render-graph pass that estimates the AO: "ssao" or "gtao".
const char* estimatorPassName(passes::AoEstimator estimator);

// For each estimator: full-frame AO at each sample count, then for each of
// the view's gazes GD-SSAO at each scale and each smaller budget, all on
// `base` (the view's settings).
std::vector<Variant> makeVariants(const passes::DeferredFrameSettings& base,
                                  const std::vector<BenchGaze>& gazes,
                                  const std::vector<passes::AoEstimator>& estimators,
                                  const gpu::ContextInfo& info);

// The variant of `variants` that is full-frame with n samples of
// `estimator`, or null.
const Variant* findFull(const std::vector<Variant>& variants, passes::AoEstimator estimator,
                        int samples);

}  // namespace fovea::tools::bench
