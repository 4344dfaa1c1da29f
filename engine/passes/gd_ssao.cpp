#include "engine/passes/gd_ssao.hpp"

#include <cmath>
#include <span>

#include "engine/passes/foveation_views.hpp"

namespace fovea::passes {
namespace {

const std::vector<gpu::ShaderDefine> gazeDefines = {{"GAZE_DEPENDENT", ""}};

}  // namespace

const char* aoModeName(AoMode mode) {
  switch (mode) {
    case AoMode::off: return "off";
    case AoMode::full: return "full";
    case AoMode::gaze: return "gaze";
  }
  return "?";
}

std::optional<AoMode> parseAoMode(std::string_view name) {
  for (AoMode mode : {AoMode::off, AoMode::full, AoMode::gaze})
    if (name == aoModeName(mode)) return mode;
  return std::nullopt;
}

std::vector<gpu::ShaderProgramDesc> gdSsaoShaderPrograms() { return {ssaoProgram(gazeDefines)}; }

void setFoveationUniforms(const gpu::Program& program, const foveation::SampleBudget& budget) {
  program.set("foveaCmPerPx", budget.cmPerPx);
  program.set("foveaHalfSizePx", budget.halfSizePx);
  program.set("foveaDistanceCm", budget.distanceCm);
  program.set("foveaGazeCm", budget.gazeCm);
  program.set("foveaMinSamples", budget.minSamples);
  program.set("foveaMaxSamples", budget.maxSamples);
  program.set("foveaScale", static_cast<float>(budget.scale));
  program.set("foveaDisplayLimitCpd", static_cast<float>(budget.displayLimitCpd));
  program.set("foveaTan2Thresholds[0]", std::span<const float>(budget.tan2Thresholds));
}

core::Result<GdSsaoOutputs> addGdSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          const GdSsaoInputs& inputs,
                                          const GdSsaoSettings& settings) {
  GdSsaoOutputs outputs;
  // A gaze that is not a finite position is an invalid gaze: full quality,
  // never a NaN in the budget.
  const foveation::FoveaGaze& gaze = inputs.gaze;
  const bool gazeUsable = std::isfinite(gaze.positionPx.x) && std::isfinite(gaze.positionPx.y);
  const foveation::FoveaAdjustment& adjustment = gaze.adjustment;
  const bool fallBack = adjustment.fullQuality || (!gazeUsable && !adjustment.atScreenCentre);
  outputs.effectiveMode = fallBack && settings.mode == AoMode::gaze ? AoMode::full : settings.mode;
  if (outputs.effectiveMode == AoMode::off) return outputs;
  if (auto valid = settings.foveation.validate("GD-SSAO settings"); !valid)
    return std::unexpected(valid.error());
  if (!(adjustment.scaleMultiplier >= 1.0) || !std::isfinite(adjustment.scaleMultiplier))
    return core::fail("GD-SSAO: scale multiplier ", adjustment.scaleMultiplier,
                      "; expected a finite number >= 1");

  SsaoSettings ssao = settings.ssao;
  ssao.kernelSize = settings.foveation.maxSamples;  // same kernel in both modes
  ssao.sampleCount = settings.foveation.maxSamples;
  if (outputs.effectiveMode == AoMode::gaze) {
    const foveation::DisplayGeometry display = inputs.display.withRenderSize(graph.outputSize());
    foveation::FoveationSettings foveation = settings.foveation;
    foveation.scale *= adjustment.scaleMultiplier;
    const glm::dvec2 centre = adjustment.atScreenCentre ? display.centrePx() : gaze.positionPx;
    outputs.budget = foveation::makeSampleBudget(display, centre, foveation);
    ssao.extraDefines.insert(ssao.extraDefines.end(), gazeDefines.begin(), gazeDefines.end());
    const auto budget = outputs.budget;
    auto chained = ssao.setExtraUniforms;
    ssao.setExtraUniforms = [budget, chained](const gpu::Program& program) {
      setFoveationUniforms(program, budget);
      if (chained) chained(program);
    };
    auto samples = addSampleCountMapPass(graph, shaders, outputs.budget);
    if (!samples) return std::unexpected(samples.error());
    outputs.samples = *samples;
  }

  auto raw = addSsaoPass(
      graph, shaders,
      {.depth = inputs.depth, .normals = inputs.normals, .projection = inputs.projection}, ssao);
  if (!raw) return std::unexpected(raw.error());
  outputs.aoRaw = raw->ao;
  outputs.ao = raw->ao;
  if (settings.blur) {
    auto blurred = addBilateralBlurPass(graph, shaders,
                                        {.ao = raw->ao,
                                         .depth = inputs.depth,
                                         .normals = inputs.normals,
                                         .projection = inputs.projection},
                                        settings.blurSettings);
    if (!blurred) return std::unexpected(blurred.error());
    outputs.ao = blurred->ao;
  }
  return outputs;
}

}  // namespace fovea::passes
