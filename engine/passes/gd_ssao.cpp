#include "engine/passes/gd_ssao.hpp"

#include <cmath>

#include "engine/passes/ao_estimator.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ao_plan.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/multirate_ao.hpp"

namespace fovea::passes {

namespace {

constexpr AoMode kAoModes[] = {AoMode::off, AoMode::full, AoMode::gaze, AoMode::multirate};

}  // namespace

const char* aoModeName(AoMode mode) {
  switch (mode) {
    case AoMode::off: return "off";
    case AoMode::full: return "full";
    case AoMode::gaze: return "gaze";
    case AoMode::multirate: return "multirate";
  }
  return "?";
}

std::optional<AoMode> parseAoMode(std::string_view name) {
  for (AoMode mode : kAoModes)
    if (name == aoModeName(mode)) return mode;
  return std::nullopt;
}

std::string aoModeNames(std::string_view separator) {
  std::string names;
  for (AoMode mode : kAoModes) {
    if (!names.empty()) names += separator;
    names += aoModeName(mode);
  }
  return names;
}

bool isGazeDependent(AoMode mode) { return mode == AoMode::gaze || mode == AoMode::multirate; }

void applyAoChoice(GdSsaoSettings& settings, const ao::AoChoice& choice) {
  if (choice.estimator) settings.estimator = *choice.estimator;
  if (choice.radiusM) settings.radiusM = *choice.radiusM;
  if (choice.intensity) settings.intensity = *choice.intensity;
}

const char* aoEstimatorPassName(AoEstimator estimator) {
  return estimator == AoEstimator::gtao ? "gtao" : "ssao";
}

// By the passes' kind tags (graph/pass_kind.hpp), never their names.
std::optional<double> aoEstimatorMs(const gpu::FrameTimings& timings) {
  return graph::passKindMs(timings, {graph::PassKind::aoEstimator});
}

std::optional<double> aoBlurMs(const gpu::FrameTimings& timings) {
  return graph::passKindMs(timings, {graph::PassKind::aoBlur});
}

std::optional<double> aoChainMs(const gpu::FrameTimings& timings) {
  return graph::aoChainKindsMs(timings);
}

namespace {

// The temporal passes' view of the frame so far (its AO, once made).
AoTemporalInputs temporalInputs(const GdSsaoInputs& inputs, const AoPlan& plan,
                                const GdSsaoOutputs& outputs) {
  return {.ao = outputs.ao,
          .aoInput = outputs.aoInput,
          .projection = inputs.projection,
          .view = inputs.view,
          .budget = plan.budget,
          .sampleCount = plan.ssao.sampleCount,
          .rateTiles = outputs.rateTiles,
          .rateTileSizePx = outputs.rateTileSizePx,
          .historyCount = outputs.historyCount,
          .fullQualitySamples = plan.fullQualitySamples};
}

// The estimator and the blur at the render resolution.
core::Result<void> addAtRenderSize(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                   const GdSsaoInputs& inputs, const AoPlan& plan,
                                   const std::optional<AoFrameReduction>& reduction,
                                   GdSsaoOutputs& outputs) {
  auto raw = addAoEstimatorPass(
      graph, shaders, plan,
      {.aoInput = outputs.aoInput, .projection = inputs.projection, .reduction = reduction},
      std::nullopt);
  if (!raw) return std::unexpected(raw.error());
  outputs.aoRaw = outputs.ao = *raw;
  if (!plan.blur) return {};
  auto blurred = addBilateralBlurPass(
      graph, shaders, {.ao = *raw, .aoInput = outputs.aoInput, .projection = inputs.projection},
      plan.blurSettings);
  if (!blurred) return std::unexpected(blurred.error());
  outputs.ao = blurred->ao;
  return {};
}

// The plan's AO on its rate grids, upsampled.
core::Result<void> addOnRateGrids(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                  const GdSsaoInputs& inputs, const AoPlan& plan,
                                  const AoRateTileTextures& tiles,
                                  const std::optional<AoFrameReduction>& reduction,
                                  GdSsaoOutputs& outputs) {
  auto added = addAoOnRateGrids(graph, shaders, plan,
                                {.aoInput = outputs.aoInput,
                                 .projection = inputs.projection,
                                 .tiles = tiles,
                                 .reduction = reduction});
  if (!added) return std::unexpected(added.error());
  outputs.ao = added->ao;
  outputs.rawPerRate = added->raw;
  return {};
}

}  // namespace

core::Result<GdSsaoOutputs> addGdSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          const GdSsaoInputs& inputs,
                                          const GdSsaoSettings& settings) {
  auto plan = planAo(inputs, settings, graph.outputSize());
  if (!plan) return std::unexpected(plan.error());
  GdSsaoOutputs outputs;
  outputs.effectiveMode = plan->mode;
  if (plan->mode == AoMode::off) return outputs;
  if (plan->budget) {
    outputs.budget = *plan->budget;
    auto samples = addSampleCountMapPass(graph, shaders, outputs.budget);
    if (!samples) return std::unexpected(samples.error());
    outputs.samples = *samples;
  }
  AoRateTileTextures tiles;
  if (plan->onRateGrids()) {
    tiles = addAoRateTilesPass(graph, *plan->rateTiles);
    outputs.rateTiles = tiles.codes;
    outputs.rateTileSizePx = tiles.tileSizePx;
    outputs.rateTileClasses = *plan->rateTiles;
  }
  auto aoInput = addAoInputPass(
      graph, shaders,
      {.depth = inputs.depth, .normals = inputs.normals, .projection = inputs.projection});
  if (!aoInput) return std::unexpected(aoInput.error());
  outputs.aoInput = *aoInput;

  std::optional<AoFrameReduction> reduction;
  if (plan->reducesFrameSamples()) {
    // Fewer samples where the reprojected history makes up the rest.
    const AoTemporalInputs temporal = temporalInputs(inputs, *plan, outputs);
    auto count = addAoReprojectPass(graph, shaders, temporal, *plan->temporal, *inputs.history);
    if (!count) return core::prefixed(count.error(), "GD-SSAO: ");
    outputs.historyCount = *count;
    reduction = aoFrameReduction(*count, temporal, *plan->temporal);
  }
  auto added = plan->onRateGrids()
                   ? addOnRateGrids(graph, shaders, inputs, *plan, tiles, reduction, outputs)
                   : addAtRenderSize(graph, shaders, inputs, *plan, reduction, outputs);
  if (!added) return std::unexpected(added.error());

  if (plan->temporal) {
    auto accumulated = addAoTemporalPass(graph, shaders, temporalInputs(inputs, *plan, outputs),
                                         *plan->temporal, *inputs.history);
    if (!accumulated) return core::prefixed(accumulated.error(), "GD-SSAO: ");
    outputs.ao = accumulated->ao;
    outputs.historyWeight = accumulated->weight;
    outputs.temporalCap = plan->temporal->historySamples;
  }
  return outputs;
}

}  // namespace fovea::passes
