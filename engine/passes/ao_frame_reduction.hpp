#pragma once
// Temporal accumulation's per-frame work reduction (ao_temporal.hpp,
// AoTemporalSettings::frameSampleDivisor), as either estimator takes it:
// where a pixel's reprojected history holds h >= cap - n samples (and n is
// below the full-quality count), the estimator spends max(1, ceil(n /
// divisor)) of its budget instead of n (shaders/include/ao_reproject.glsl,
// aoFrameSamples). The programs read h with FRAME_SAMPLES defined, on the
// render resolution or on a rate's grid (at the pixel each sample stands for).
#include <string_view>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

struct AoFrameReduction {
  graph::Texture historyCount;  // R16F h per render pixel (addAoReprojectPass)
  int historyCap = 32;
  int divisor = 1;
  // n at or above which nothing is reduced (<= historyCap; 0: historyCap).
  int fullQualitySamples = 0;
};

// Fails, naming `pass`, on a missing texture, a cap below 1 or a divisor below 1.
core::Result<void> checkAoFrameReduction(const AoFrameReduction& reduction, std::string_view pass);
// The program's variant that reads the history count.
gpu::ShaderProgramDesc withAoFrameReduction(gpu::ShaderProgramDesc program);
void setAoFrameReductionUniforms(const gpu::Program& program, const AoFrameReduction& reduction);

}  // namespace fovea::passes
