#include "engine/passes/gd_ssao.hpp"

#include <cmath>

#include "engine/passes/ao_input.hpp"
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

core::Result<AoGazeBudget> resolveAoGazeBudget(const foveation::DisplayGeometry& display,
                                               const foveation::FoveaGaze& gaze,
                                               const GdSsaoSettings& settings) {
  AoGazeBudget resolved;
  // A gaze without a finite position is a lost gaze: full quality, never a
  // NaN in the budget. A finite one far off is pulled in (renderableGazePx).
  const std::optional<glm::dvec2> gazePx =
      foveation::renderableGazePx(gaze.positionPx, display.centrePx());
  const foveation::FoveaAdjustment& adjustment = gaze.adjustment;
  const bool fallBack = adjustment.fullQuality || (!gazePx && !adjustment.atScreenCentre);
  resolved.effectiveMode =
      fallBack && isGazeDependent(settings.mode) ? AoMode::full : settings.mode;
  if (resolved.effectiveMode == AoMode::off) return resolved;
  if (settings.uniformRate != foveation::kAoRateFull && settings.mode != AoMode::full)
    return core::fail("AO uniform rate ", settings.uniformRate, " with mode ",
                      aoModeName(settings.mode), "; a uniform rate applies to full mode only");
  if (settings.uniformRate != foveation::kAoRateFull &&
      settings.uniformRate != foveation::kAoRateHalf &&
      settings.uniformRate != foveation::kAoRateQuarter)
    return core::fail("AO uniform rate ", settings.uniformRate, "; expected 1, 2 or 4");
  if (auto valid = settings.foveation.validate("GD-SSAO settings"); !valid)
    return std::unexpected(valid.error());
  // The display is configuration, not a per-frame reading: a 0 cm screen has
  // no value to clamp to, so it is refused even while the gaze has fallen
  // back (the error then shows at once, not when the tracker first sees an eye).
  if (isGazeDependent(settings.mode))
    if (auto valid = display.check("GD-SSAO display"); !valid)
      return std::unexpected(valid.error());
  if (!(adjustment.scaleMultiplier >= 1.0) || !std::isfinite(adjustment.scaleMultiplier))
    return core::fail("GD-SSAO: scale multiplier ", adjustment.scaleMultiplier,
                      "; expected a finite number >= 1");
  if (isGazeDependent(resolved.effectiveMode)) {
    foveation::FoveationSettings foveation = settings.foveation;
    foveation.scale *= adjustment.scaleMultiplier;
    resolved.gazePx = adjustment.atScreenCentre ? display.centrePx() : *gazePx;
    resolved.scale = foveation.scale;
    resolved.budget = foveation::makeSampleBudget(display, resolved.gazePx, foveation);
  }
  return resolved;
}

int aoTemporalCapOf(const GdSsaoSettings& settings) {
  if (settings.temporal.historySamples > 0) return settings.temporal.historySamples;
  // The periphery's few samples a frame need a long memory to stop
  // flickering; the white spot never accumulates (fullQualitySamples).
  return (isGazeDependent(settings.mode) ? 4 : 1) * settings.foveation.maxSamples;
}

int aoKernelSize(const GdSsaoSettings& settings) {
  const int nmax = settings.foveation.maxSamples;
  if (!settings.temporal.enabled || settings.mode != AoMode::full) return nmax;
  constexpr int kMostKernelSamples = 64;  // SSAO_MAX_KERNEL_SIZE
  return std::min(kMostKernelSamples, std::max(nmax, aoTemporalCapOf(settings)));
}

namespace {

// The frame index that turns the kernel and noise: the history's with
// temporal accumulation, else 0 (today's output).
std::uint32_t aoFrameIndex(const GdSsaoInputs& inputs, const GdSsaoSettings& settings) {
  return settings.temporal.enabled && inputs.history ? inputs.history->frameIndex() : 0u;
}

// The multirate mode, and full mode at a uniform rate below 1: the
// multi-rate node (its lost-gaze fallback already resolved into `outputs`).
core::Result<GdSsaoOutputs> addOnRateGrids(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                           const GdSsaoInputs& inputs,
                                           const GdSsaoSettings& settings, GdSsaoOutputs outputs) {
  MultiRateAoSettings multiRate{.ao = settings, .tileSizePx = settings.rateTileSizePx, .tiles = {}};
  multiRate.ao.mode = outputs.effectiveMode;
  multiRate.ao.ssao.frameIndex = aoFrameIndex(inputs, settings);
  if (outputs.effectiveMode == AoMode::full)
    multiRate.tiles = foveation::uniformAoRateTiles(graph.outputSize(), settings.uniformRate,
                                                    settings.rateTileSizePx);
  auto added = addMultiRateAoPass(graph, shaders, inputs, multiRate);
  if (!added) return std::unexpected(added.error());
  outputs.ao = added->ao;
  outputs.aoInput = added->aoInput;
  outputs.rateTiles = added->tiles.codes;
  outputs.rateTileSizePx = added->tiles.tileSizePx;
  outputs.rateTileClasses = added->rateTiles;
  outputs.budget = added->budget;
  if (outputs.effectiveMode == AoMode::multirate) {
    auto samples = addSampleCountMapPass(graph, shaders, outputs.budget);
    if (!samples) return std::unexpected(samples.error());
    outputs.samples = *samples;
  }
  return outputs;
}

// The temporal settings with the node's cap made explicit.
AoTemporalSettings temporalSettings(const GdSsaoSettings& settings) {
  AoTemporalSettings temporal = settings.temporal;
  temporal.historySamples = aoTemporalCapOf(settings);
  return temporal;
}

// What the temporal passes read of the frame so far (its AO, once made).
AoTemporalInputs temporalInputs(const GdSsaoInputs& inputs, const GdSsaoSettings& settings,
                                const GdSsaoOutputs& outputs) {
  AoTemporalInputs temporal{
      .ao = outputs.ao,
      .aoInput = outputs.aoInput,
      .projection = inputs.projection,
      .view = inputs.view,
      .budget = std::nullopt,
      .sampleCount = settings.foveation.maxSamples,
      .rateTiles = outputs.rateTiles,
      .rateTileSizePx = outputs.rateTileSizePx,
      .historyCount = outputs.historyCount,
      // Asked for gaze dependence (even if the lost gaze made
      // it full): N = Nmax is full quality, never accumulated.
      .fullQualitySamples = isGazeDependent(settings.mode) ? settings.foveation.maxSamples : 0};
  if (isGazeDependent(outputs.effectiveMode)) temporal.budget = outputs.budget;
  return temporal;
}

// Gaze and full mode at the render resolution: the AO input, the estimator
// and the blur.
core::Result<GdSsaoOutputs> addAtRenderSize(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                            const GdSsaoInputs& inputs,
                                            const GdSsaoSettings& settings,
                                            const AoGazeBudget& resolved, GdSsaoOutputs outputs) {
  SsaoSettings ssao = settings.ssao;
  ssao.radiusM = settings.radiusM;
  ssao.kernelSize = aoKernelSize(settings);  // same kernel in every mode
  ssao.sampleCount = settings.foveation.maxSamples;
  ssao.frameIndex = aoFrameIndex(inputs, settings);
  GtaoSettings gtao = settings.gtao;
  gtao.radiusM = settings.radiusM;
  gtao.sampleCount = settings.foveation.maxSamples;
  if (settings.temporal.enabled) gtao.frameIndex = ssao.frameIndex;
  if (resolved.budget) {
    outputs.budget = *resolved.budget;
    ssao.budget = outputs.budget;
    gtao.budget = outputs.budget;
    auto samples = addSampleCountMapPass(graph, shaders, outputs.budget);
    if (!samples) return std::unexpected(samples.error());
    outputs.samples = *samples;
  }

  auto aoInput = addAoInputPass(
      graph, shaders,
      {.depth = inputs.depth, .normals = inputs.normals, .projection = inputs.projection});
  if (!aoInput) return std::unexpected(aoInput.error());
  outputs.aoInput = *aoInput;
  if (settings.estimator == AoEstimator::gtao) {
    auto raw =
        addGtaoPass(graph, shaders, {.aoInput = *aoInput, .projection = inputs.projection}, gtao);
    if (!raw) return std::unexpected(raw.error());
    outputs.aoRaw = raw->ao;
  } else {
    SsaoInputs ssaoInputs{.aoInput = *aoInput, .projection = inputs.projection};
    if (settings.temporal.enabled && settings.temporal.frameSampleDivisor > 1) {
      // Fewer samples where the reprojected history makes up the rest.
      const AoTemporalInputs temporal = temporalInputs(inputs, settings, outputs);
      auto count =
          addAoReprojectPass(graph, shaders, temporal, temporalSettings(settings), *inputs.history);
      if (!count) return core::prefixed(count.error(), "GD-SSAO: ");
      outputs.historyCount = *count;
      ssaoInputs.reduction = ssaoFrameReduction(*count, temporal, temporalSettings(settings));
    }
    auto raw = addSsaoPass(graph, shaders, ssaoInputs, ssao);
    if (!raw) return std::unexpected(raw.error());
    outputs.aoRaw = raw->ao;
  }
  outputs.ao = outputs.aoRaw;
  if (settings.blur) {
    auto blurred = addBilateralBlurPass(
        graph, shaders, {.ao = outputs.aoRaw, .aoInput = *aoInput, .projection = inputs.projection},
        settings.blurSettings);
    if (!blurred) return std::unexpected(blurred.error());
    outputs.ao = blurred->ao;
  }
  return outputs;
}

// The temporal accumulation over the chain's final AO, with this frame's
// per-pixel N (the budget, or Nmax everywhere) and, on rate grids, the tiles.
core::Result<void> addTemporal(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                               const GdSsaoInputs& inputs, const GdSsaoSettings& settings,
                               GdSsaoOutputs& outputs) {
  const AoTemporalInputs temporal = temporalInputs(inputs, settings, outputs);
  auto accumulated =
      addAoTemporalPass(graph, shaders, temporal, temporalSettings(settings), *inputs.history);
  if (!accumulated) return core::prefixed(accumulated.error(), "GD-SSAO: ");
  outputs.ao = accumulated->ao;
  outputs.historyWeight = accumulated->weight;
  return {};
}

}  // namespace

core::Result<GdSsaoOutputs> addGdSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          const GdSsaoInputs& inputs,
                                          const GdSsaoSettings& settings) {
  GdSsaoOutputs outputs;
  const foveation::DisplayGeometry display = inputs.display.withRenderSize(graph.outputSize());
  auto resolved = resolveAoGazeBudget(display, inputs.gaze, settings);
  if (!resolved) return std::unexpected(resolved.error());
  outputs.effectiveMode = resolved->effectiveMode;
  if (outputs.effectiveMode == AoMode::off) return outputs;
  if (settings.temporal.enabled && !inputs.history)
    return core::fail(
        "GD-SSAO: temporal accumulation needs the view's AoHistory "
        "(GdSsaoInputs::history), found none");
  if (settings.temporal.enabled && settings.temporal.frameSampleDivisor > 1 &&
      (settings.estimator == AoEstimator::gtao || settings.mode == AoMode::multirate ||
       settings.uniformRate != foveation::kAoRateFull))
    return core::fail("GD-SSAO: a frame sample divisor of ", settings.temporal.frameSampleDivisor,
                      " reduces the hemisphere estimator's samples at the render resolution "
                      "only; expected 1 with ",
                      settings.estimator == AoEstimator::gtao ? "gtao" : "rate grids");
  const bool onRateGrids =
      outputs.effectiveMode == AoMode::multirate ||
      (outputs.effectiveMode == AoMode::full && settings.uniformRate != foveation::kAoRateFull);
  auto added = onRateGrids ? addOnRateGrids(graph, shaders, inputs, settings, std::move(outputs))
                           : addAtRenderSize(graph, shaders, inputs, settings, *resolved,
                                             std::move(outputs));
  if (!added) return std::unexpected(added.error());
  if (settings.temporal.enabled)
    if (auto ok = addTemporal(graph, shaders, inputs, settings, *added); !ok)
      return std::unexpected(ok.error());
  return added;
}

}  // namespace fovea::passes
