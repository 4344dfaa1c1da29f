#pragma once
// The rows of one view: one per method and gaze, with the medians of the
// method's times and their ratios to full-32's, and its AO's errors against
// each reference, over the whole image and foveated, and its JND
// (bench_jnd.hpp); the AO images are written beside them. bench_results.hpp
// turns the rows into files.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/foveation/display_geometry.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_options.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/bench_variants.hpp"

namespace fovea::tools::bench {

// A view's reference AO images, in kReferenceNames' order, top row first.
using References = std::array<const std::vector<float>*, kReferenceNames.size()>;

// Whole-image errors of the full-frame methods, on all cores.
void fullFrameErrors(std::vector<Variant>& variants, const References& refs, glm::ivec2 size);

// Appends to the run's rows; writes the GD-SSAO variants' AO images and the
// white spot of GD-SSAO s=1 into o.out/images.
class Report {
 public:
  Report(const Options& o, const BenchMeta& meta, std::vector<BenchRow>& rows)
      : o_(o), meta_(meta), rows_(rows) {}

  // One row per method for one gaze: the full-frame methods (their foveated
  // errors measured around this gaze, inside GD-SSAO s=1's white spot) and
  // this gaze's GD-SSAO variants.
  void appendRows(const std::string& sceneName, std::size_t cameraIndex, glm::ivec2 size,
                  const std::string& viewTag, const foveation::DisplayGeometry& display,
                  const BenchGaze& gaze, int gazeIndex, const std::vector<Variant>& variants,
                  const References& refs);

 private:
  const Options& o_;
  const BenchMeta& meta_;
  std::vector<BenchRow>& rows_;
};

}  // namespace fovea::tools::bench
