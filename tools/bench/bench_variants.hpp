#pragma once
// The methods `fovea bench` compares on each view (docs/bench.md): full-frame
// SSAO at n = 2 … 64 samples, and GD-SSAO at s = 1, 1.5, 2 for each gaze. A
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
  std::string method;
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
  std::vector<double> ssaoMs, blurMs, frameMs;
  std::vector<double> frameCpuMs;  // process CPU time of the frame (llvmpipe's threads included)
  std::uint64_t lastFrame = 0;
  std::vector<float> ao;     // blurred, top row first
  std::vector<float> aoRaw;  // before the blur: bit-identical to full-32 in the white spot
  foveation::SampleBudget budget;
  // Full-frame methods: the whole-image errors against each reference, which
  // no gaze changes, computed once per view.
  std::array<image::ErrorMeasures, kReferenceNames.size()> global{};

  std::string label() const { return methodLabel(method, samples, scale); }
};

// Full-frame SSAO at each sample count, then GD-SSAO at each scale for each
// of the view's gazes, all on `base` (the view's settings).
std::vector<Variant> makeVariants(const passes::DeferredFrameSettings& base,
                                  const std::vector<BenchGaze>& gazes,
                                  const gpu::ContextInfo& info);

}  // namespace fovea::tools::bench
