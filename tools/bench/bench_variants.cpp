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

// One estimator's methods, appended to `variants`.
void appendVariants(std::vector<Variant>& variants, const passes::DeferredFrameSettings& base,
                    const std::vector<BenchGaze>& gazes, passes::AoEstimator estimator) {
  for (int n : kFullSamples) {
    Variant v;
    v.method = "full";
    v.estimator = estimator;
    v.samples = n;
    v.settings = base;
    v.settings.ao.mode = passes::AoMode::full;
    v.settings.ao.estimator = estimator;
    v.settings.ao.foveation.maxSamples = n;
    v.settings.ao.foveation.minSamples = std::min(v.settings.ao.foveation.minSamples, n);
    variants.push_back(std::move(v));
  }
  const auto gazeVariant = [&](std::size_t g, int maxSamples, double s) {
    Variant v;
    v.method = "gaze";
    v.estimator = estimator;
    v.samples = maxSamples;
    v.scale = s;
    v.gaze = static_cast<int>(g);
    v.settings = base;
    v.settings.gaze = {.positionPx = gazes[g].px, .valid = true};
    if (!gazes[g].path.empty()) v.path = &gazes[g].path;
    v.settings.ao.mode = passes::AoMode::gaze;
    v.settings.ao.estimator = estimator;
    v.settings.ao.foveation.maxSamples = maxSamples;
    v.settings.ao.foveation.scale = s;
    variants.push_back(std::move(v));
  };
  for (std::size_t g = 0; g < gazes.size(); ++g) {
    for (double s : kGazeScales) gazeVariant(g, kReferenceSamples, s);
    for (int n : kGazeBudgets) gazeVariant(g, n, 1.0);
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
  for (auto& v : variants) v.executor = std::make_unique<graph::Executor>(info);
  return variants;
}

}  // namespace fovea::tools::bench
