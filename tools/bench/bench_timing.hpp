#pragma once
// `fovea bench --timing-only` (docs/bench.md): the methods' frames timed by
// bench_measurement as in a full run, with no references, metrics, JND or
// images. One row per method and gaze: the median of every pass the graph's
// timers name, the frame, and the same estimator's full-32 time over the
// method's for the estimator's pass ("ssao" or "gtao"), the AO chain (AO
// input + estimator + blur) and the frame. Printed as a table per view and
// written as timing.csv and timing.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/timer.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/bench_variants.hpp"

namespace fovea::tools::bench {

struct TimingRow {
  std::string scene;
  int camera = 0;
  glm::ivec2 size{0};
  std::string gaze;
  glm::dvec2 gazePx{0.0};
  std::string method;  // the label: full-32, gaze-s1, gtao-full-32, ...
  passes::AoEstimator estimator = passes::AoEstimator::hemisphere;
  double meanSamples = 0.0;
  gpu::FrameTimings passes;  // per pass, the median over `frames`
  // Medians: the estimator's pass, the AO chain (AO input + estimator + blur), the frame.
  double estimatorMs = 0.0, aoChainMs = 0.0, frameMs = 0.0;
  // The same estimator's full-32 median over this method's (> 1: faster); 0
  // where not measured.
  double estimatorRatio = 0.0, aoChainRatio = 0.0, frameRatio = 0.0;
  std::vector<std::uint64_t> frames;  // the executor frames timed (1 = the first warm-up frame)
};

// The rows of one view and gaze: the full-frame methods and this gaze's GD-SSAO.
std::vector<TimingRow> timingRows(const std::string& sceneName, std::size_t cameraIndex,
                                  glm::ivec2 size, const BenchGaze& gaze, int gazeIndex,
                                  const std::vector<Variant>& variants);

// The rows of one view and gaze as a text table, headed by the view, the
// frames the medians are of and the timing mode.
std::string timingTable(const std::vector<TimingRow>& rows, int warmup,
                        const std::string& timingMode);

// timing.csv and timing.md in `dir`, rewritten whole and atomically.
core::Result<void> writeTimingResults(const std::filesystem::path& dir,
                                      const std::vector<TimingRow>& rows, const BenchMeta& meta);

}  // namespace fovea::tools::bench
