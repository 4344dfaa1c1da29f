#include "tools/bench/bench_variants.hpp"

#include <algorithm>

namespace fovea::tools::bench {
namespace {

// Full-frame counts of both estimators (ao::gtaoWork maps each n to GTAO's
// slices × steps).
const std::vector<int> kFullSamples{2, 4, 8, 16, 24, 32, 48, 64};
const std::vector<double> kGazeScales{1.0, 1.5, 2.0};
// GD-SSAO at s = 1 with smaller budgets: where it stands between full-frame
// SSAO's sample counts in error (and JND) against time.
const std::vector<int> kGazeBudgets{8, 12, 16, 24};
// Beyond the paper (issue 16), for either estimator (GTAO runs on rate grids
// since issue 28): the uniform alternative at half resolution, through the
// same upsampler, over the sample count; and the multi-rate mode at each
// scale and, at s = 1, two smaller budgets, for its error-against-time curve.
const std::vector<int> kHalfRateSamples{4, 8, 16, 32, 64};
const std::vector<int> kMultiRateBudgets{8, 16};
// With temporal accumulation: full-frame and half resolution over n with
// cap 32 (the kernel 32: a uniform n walks it over 32 / n frames), and gaze
// and multi-rate at s = 1 with the node's default cap (4·Nmax in the
// periphery; the white spot never accumulates).
const std::vector<int> kTemporalSamples{4, 8, 16};
constexpr int kUniformTemporalCap = 32;

void accumulate(passes::GdSsaoSettings& ao) {
  ao.temporal.enabled = true;
  if (ao.mode == passes::AoMode::full) ao.temporal.historySamples = kUniformTemporalCap;
}

// One estimator's methods, appended to `variants`.
void appendVariants(std::vector<Variant>& variants, const passes::DeferredFrameSettings& base,
                    const std::vector<BenchGaze>& gazes, passes::AoEstimator estimator) {
  const auto fullVariant = [&](const char* method, int n, int uniformRate) {
    Variant v;
    v.method = method;
    v.estimator = estimator;
    v.samples = n;
    v.settings = base;
    v.settings.ao.mode = passes::AoMode::full;
    v.settings.ao.estimator = estimator;
    v.settings.ao.foveation.maxSamples = n;
    v.settings.ao.foveation.minSamples = std::min(v.settings.ao.foveation.minSamples, n);
    v.settings.ao.rate = uniformRate;
    variants.push_back(std::move(v));
  };
  for (int n : kFullSamples) fullVariant("full", n, 1);
  for (int n : kHalfRateSamples) fullVariant("half", n, 2);
  for (int n : kTemporalSamples) {
    fullVariant("full-temporal", n, 1);
    accumulate(variants.back().settings.ao);
    fullVariant("half-temporal", n, 2);
    accumulate(variants.back().settings.ao);
  }
  const auto gazeVariant = [&](const char* method, passes::AoMode mode, std::size_t g,
                               int maxSamples, double s) {
    Variant v;
    v.method = method;
    v.estimator = estimator;
    v.samples = maxSamples;
    v.scale = s;
    v.gaze = static_cast<int>(g);
    v.settings = base;
    v.settings.gaze = {.positionPx = gazes[g].px, .valid = true};
    if (!gazes[g].path.empty()) v.path = &gazes[g].path;
    v.settings.ao.mode = mode;
    v.settings.ao.estimator = estimator;
    v.settings.ao.foveation.maxSamples = maxSamples;
    v.settings.ao.foveation.scale = s;
    variants.push_back(std::move(v));
  };
  for (std::size_t g = 0; g < gazes.size(); ++g) {
    for (double s : kGazeScales) gazeVariant("gaze", passes::AoMode::gaze, g, kReferenceSamples, s);
    for (int n : kGazeBudgets) gazeVariant("gaze", passes::AoMode::gaze, g, n, 1.0);
    for (double s : kGazeScales)
      gazeVariant("multirate", passes::AoMode::multirate, g, kReferenceSamples, s);
    for (int n : kMultiRateBudgets) gazeVariant("multirate", passes::AoMode::multirate, g, n, 1.0);
    gazeVariant("gaze-temporal", passes::AoMode::gaze, g, kReferenceSamples, 1.0);
    accumulate(variants.back().settings.ao);
    gazeVariant("multirate-temporal", passes::AoMode::multirate, g, kReferenceSamples, 1.0);
    accumulate(variants.back().settings.ao);
  }
}

}  // namespace

std::vector<std::uint64_t> Variant::timedFrames() const {
  std::vector<std::uint64_t> frames;
  for (const auto& t : timed) frames.push_back(t.frame);
  return frames;
}

const char* estimatorPassName(passes::AoEstimator estimator) {
  return passes::aoEstimatorPassName(estimator);
}

const Variant* findFull(const std::vector<Variant>& variants, passes::AoEstimator estimator,
                        int samples) {
  const auto found = std::find_if(variants.begin(), variants.end(),
                                  [&](const Variant& v) { return v.isFull(estimator, samples); });
  return found == variants.end() ? nullptr : &*found;
}

std::vector<Variant> makeVariants(const passes::DeferredFrameSettings& base,
                                  const std::vector<BenchGaze>& gazes,
                                  const std::vector<passes::AoEstimator>& estimators,
                                  const gpu::ContextInfo& info) {
  std::vector<Variant> variants;
  for (passes::AoEstimator estimator : estimators) appendVariants(variants, base, gazes, estimator);
  for (auto& v : variants) {
    v.executor = std::make_unique<graph::Executor>(info);
    if (!v.settings.ao.temporal.enabled) continue;
    v.history = std::make_unique<passes::AoHistory>();
    v.settings.aoHistory = v.history.get();
  }
  return variants;
}

}  // namespace fovea::tools::bench
