#pragma once
// Horizon-based ambient occlusion in the GTAO family (Jimenez et al. 2016)
// as a render-graph pass (shaders/gtao.frag, docs/ssao.md "Horizon-based
// AO"). Per pixel: slices through the view direction, a horizon search on
// each side of each slice in screen space, and the cosine-weighted
// visibility between the horizons integrated in closed form against the
// normal projected into the slice. Reads the decoded AO input
// (addAoInputPass); writes raw AO in R16F (1 = unoccluded) for
// addBilateralBlurPass. The CPU twin is engine/reference/gtao_reference.hpp.
//
// One program for full-frame and gaze-dependent AO, as SSAO's: each pixel's
// budget N comes from a foveation::SampleBudget (uniform without a gaze
// budget) and becomes slices × steps through ao::gtaoWork.
#include <cstdint>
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

struct GtaoInputs {
  graph::Texture aoInput;      // addAoInputPass
  glm::mat4 projection{1.0f};  // scene::reversedZInfinitePerspective
  // Temporal accumulation's work reduction: fewer samples where the history
  // makes up the rest.
  std::optional<AoFrameReduction> reduction = std::nullopt;
};

// GTAO's tuning knobs: what GdSsaoSettings lets a caller set; the AO node
// decides the rest of GtaoSettings.
struct GtaoTuning {
  // Occluders count fully up to (1 − falloff/2)·radius and not at all beyond
  // (1 + falloff/2)·radius: a ramp centred on the ray-traced reference's
  // hard cut-off at the radius.
  float falloffFraction = 0.2f;  // in [0, 2]
  // The thickness heuristic: a step whose horizon lies below the highest so
  // far pulls that horizon down by this fraction of the gap, so a thin
  // occluder's shadow fades behind it. 0: every surface infinitely thick.
  float thicknessBlend = 0.0f;  // in [0, 1)
  // Occluders are slabs this deep behind the depth buffer, along the eye
  // ray, as the screen-space ground truth takes them (reference::
  // heightfieldAo): a surface whose visible front lies beyond the radius
  // still occludes where its slab reaches into it (the hidden side of a
  // column next to the floor). 0: the front alone.
  float thicknessM = 0.25f;  // finite, ≥ 0
};

struct GtaoSettings {
  float radiusM = 0.5f;
  float falloffFraction = GtaoTuning{}.falloffFraction;  // GtaoTuning says what each is
  float thicknessBlend = GtaoTuning{}.thicknessBlend;
  float thicknessM = GtaoTuning{}.thicknessM;
  int sampleCount = 32;  // uniform per-pixel budget, 1 … ao::gtaoMaxSamples
  // GD-SSAO's per-pixel budget N(E); none: every pixel sampleCount.
  std::optional<foveation::SampleBudget> budget;
  // Shifts the noise; the same index gives the same image.
  std::uint32_t frameIndex = 0;
};

struct GtaoOutputs {
  graph::Texture ao;  // R16F, raw (noisy)
};

gpu::ShaderProgramDesc gtaoProgram();
// On one rate's grid (multi-rate AO, uniform half and quarter resolution).
gpu::ShaderProgramDesc gtaoProgramAtRate(int rate);
// Every GTAO variant: the render resolution and each rate, with and without
// the frame reduction (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> gtaoShaderPrograms();

// Fails on invalid settings, a projection that is not reversed-Z infinite,
// an empty input handle, or a shader that does not compile.
core::Result<GtaoOutputs> addGtaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                      const GtaoInputs& inputs, const GtaoSettings& settings);
// GTAO on one rate's grid (ao_rate_grid.hpp), as addSsaoPassAtRate: named
// "gtao rate N", its output "ao raw rate N"; where the tiles do not compute
// `rate` a sample is not written.
core::Result<GtaoOutputs> addGtaoPassAtRate(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GtaoInputs& inputs, const GtaoSettings& settings,
                                            const AoRateGrid& grid);

}  // namespace fovea::passes
