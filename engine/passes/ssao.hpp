#pragma once
// Normal-oriented hemisphere SSAO as a render-graph pass (shaders/ssao.frag,
// docs/ssao.md). Reads the decoded AO input (addAoInputPass: view normal and
// view z, one fetch per sample); writes raw AO in R16F (1 = unoccluded),
// still carrying the 4 × 4 noise pattern that addBilateralBlurPass removes.
// The input and the graph output must have the same size.
//
// Full-frame and gaze-dependent SSAO are one program: each pixel's count
// comes from a foveation::SampleBudget, uniform unless the settings carry a
// gaze budget, so the fovea equals full-frame SSAO on any driver.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/ao_frame_reduction.hpp"
#include "engine/passes/ao_rate_grid.hpp"

namespace fovea::passes {

struct SsaoInputs {
  graph::Texture aoInput;      // addAoInputPass
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
  std::optional<AoFrameReduction> reduction = std::nullopt;
};

// The hemisphere estimator's tuning knobs: what GdSsaoSettings lets a
// caller set; the AO node decides the rest of SsaoSettings.
struct SsaoTuning {
  float biasM = 0.02f;             // constant part of the bias
  float biasDepthFactor = 0.005f;  // plus this × view depth (m per m)
};

struct SsaoSettings {
  float radiusM = 0.5f;
  float biasM = SsaoTuning{}.biasM;
  float biasDepthFactor = SsaoTuning{}.biasDepthFactor;
  int kernelSize = 32;   // ≤ 64; the first kernelSize Halton samples
  int sampleCount = 32;  // uniform per-pixel count, 1 ≤ sampleCount ≤ kernelSize
  // GD-SSAO's per-pixel budget N(E) (foveation::makeSampleBudget); none:
  // every pixel sampleCount. Counts are clamped to [1, kernelSize].
  std::optional<foveation::SampleBudget> budget;
  // Per-frame rotation for temporal accumulation (ao_temporal.hpp): at a
  // pixel whose count N < kernelSize, frame f uses kernel samples
  // (start + j) mod kernelSize, start = (f·N) mod kernelSize, and the 4 × 4
  // noise turned by a further f × the golden angle (π(3 − √5)), so over
  // frames the periphery's few samples walk the whole kernel. Where
  // N == kernelSize nothing changes, and frame 0 is the unrotated output
  // everywhere.
  unsigned frameIndex = 0;
};

// (cos, sin) of frame f's extra noise angle, f × the golden angle mod 2π.
glm::vec2 ssaoFrameRotation(unsigned frameIndex);

struct SsaoOutputs {
  graph::Texture ao;  // R16F, raw (noisy)
};

// The one SSAO program, the AO input's and the bilateral blur's (for the
// shader catalogue).
gpu::ShaderProgramDesc ssaoProgram();
// The variant that reads AoFrameReduction's history count (on a rate's
// grid when rate > 0).
gpu::ShaderProgramDesc ssaoFrameReductionProgram(int rate = 0);
std::vector<gpu::ShaderProgramDesc> ssaoShaderPrograms();

// Hands a frame's SampleBudget to a program that includes
// shaders/include/foveation.glsl (the SSAO pass, and the foveation views).
void setFoveationUniforms(const gpu::Program& program, const foveation::SampleBudget& budget);

// Fails on invalid settings, a projection that is not reversed-Z infinite,
// an empty input handle, or a shader that does not compile.
core::Result<SsaoOutputs> addSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const SsaoInputs& inputs, const SsaoSettings& settings);

// Multi-rate AO (passes/multirate_ao.hpp): SSAO on one rate's grid
// (ao_rate_grid.hpp); where the tiles do not compute `rate` a sample is 1.
gpu::ShaderProgramDesc ssaoProgramAtRate(int rate);
// Named "ssao rate N"; its output "ao raw rate N".
core::Result<SsaoOutputs> addSsaoPassAtRate(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const SsaoInputs& inputs, const SsaoSettings& settings,
                                            const AoRateGrid& grid);

}  // namespace fovea::passes
