#pragma once
// What the AO node (addGdSsaoPass) computes in a frame, resolved once from
// the settings, the gaze, the display and the history (issue 28): the mode
// in force after a lost gaze's fallback, the budget N(E), the rate of every
// tile, the estimator's complete settings, the blur's and the temporal
// accumulation's. The sub-passes read the plan; nothing writes the caller's
// settings, and no sub-pass resolves the gaze again.
//
// The axes it is made of are independent (docs/ARCHITECTURE.md, "The AO
// node's axes"): estimator {hemisphere, gtao} × mode {full, gaze,
// multirate} × rate {1, 2, 4} × temporal {off, accumulate, accumulate with
// a frame divisor}: 54 cells, each of which runs.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/passes/gd_ssao.hpp"

namespace fovea::passes {

struct AoPlan {
  AoMode mode = AoMode::off;  // in force: a lost gaze makes the gaze-dependent modes full
  AoEstimator estimator = defaultAoEstimator;
  // The gaze-dependent modes: N(E) per pixel, the gaze point it was made
  // for (the screen centre under the centre fallback) and s with the gaze's
  // widening. Full mode: none (every pixel Nmax).
  std::optional<foveation::SampleBudget> budget;
  glm::dvec2 gazePx{0.0};
  double scale = 1.0;
  // On rate grids (multirate, or a rate above 1, or tiles given by the
  // caller): each tile's rate; none: the render resolution.
  std::optional<foveation::AoRateTiles> rateTiles;
  SsaoSettings ssao;  // complete: radius, kernel, Nmax, budget, frame index
  GtaoSettings gtao;  // complete: radius, Nmax, budget, frame index
  bool blur = true;
  // The blur's thresholds; also the upsampling's, with or without the blur.
  BilateralBlurSettings blurSettings;
  // With temporal accumulation: its settings with the cap explicit, and
  // the count at or above which nothing accumulates (the gaze modes' Nmax,
  // full mode 0).
  std::optional<AoTemporalSettings> temporal;
  int fullQualitySamples = 0;

  bool onRateGrids() const { return rateTiles.has_value(); }
  bool reducesFrameSamples() const { return temporal && temporal->frameSampleDivisor > 1; }
};

// Checks every setting (the rate, the foveation, the tile size, the
// temporal divisor, the display in the gaze-dependent modes, the gaze's
// scale multiplier, the history's presence and the caller's tiles) and
// fails with what was wrong; mode off gives a plan with mode off and
// nothing else. `renderPx` is the graph's output size.
core::Result<AoPlan> planAo(const GdSsaoInputs& inputs, const GdSsaoSettings& settings,
                            glm::ivec2 renderPx);

}  // namespace fovea::passes
