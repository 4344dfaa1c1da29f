#include "engine/passes/ao_plan.hpp"

#include <algorithm>
#include <cmath>

#include "engine/ao/gtao_work.hpp"
#include "engine/ao/ssao_kernel.hpp"

namespace fovea::passes {
namespace {

bool isRate(int rate) {
  return rate == foveation::kAoRateFull || rate == foveation::kAoRateHalf ||
         rate == foveation::kAoRateQuarter;
}

// The values that are configuration, not per-frame readings: refused even
// while the gaze has fallen back, so a bad one shows at once, not when the
// tracker first sees an eye.
core::Result<void> checkSettings(const GdSsaoInputs& inputs, const GdSsaoSettings& settings,
                                 const foveation::DisplayGeometry& display) {
  if (!isRate(settings.rate)) return core::fail("AO rate ", settings.rate, "; expected 1, 2 or 4");
  if (auto valid = settings.foveation.validate("GD-SSAO settings"); !valid)
    return std::unexpected(valid.error());
  if (settings.rateTileSizePx < 16 || settings.rateTileSizePx % 16 != 0)
    return core::fail("GD-SSAO: rate tile size ", settings.rateTileSizePx,
                      " px; expected a multiple of 16 (whole 4 x 4 blocks of quarter-rate "
                      "samples)");
  if (isGazeDependent(settings.mode))
    if (auto valid = display.check("GD-SSAO display"); !valid)
      return std::unexpected(valid.error());
  if (!(inputs.gaze.adjustment.scaleMultiplier >= 1.0) ||
      !std::isfinite(inputs.gaze.adjustment.scaleMultiplier))
    return core::fail("GD-SSAO: scale multiplier ", inputs.gaze.adjustment.scaleMultiplier,
                      "; expected a finite number >= 1");
  if (settings.temporal.enabled && !inputs.history)
    return core::fail(
        "GD-SSAO: temporal accumulation needs the view's AoHistory "
        "(GdSsaoInputs::history), found none");
  if (settings.temporal.enabled && settings.temporal.frameSampleDivisor < 1)
    return core::fail("GD-SSAO: frame sample divisor ", settings.temporal.frameSampleDivisor,
                      "; expected 1 (off) or more");
  if (inputs.rateTiles && settings.rate != foveation::kAoRateFull)
    return core::fail("GD-SSAO: rate ", settings.rate,
                      " with the caller's rate tiles; give one or the other");
  return {};
}

core::Result<void> checkGivenTiles(const foveation::AoRateTiles& tiles, glm::ivec2 renderPx,
                                   int tileSizePx) {
  const glm::ivec2 expected = (renderPx + (tileSizePx - 1)) / tileSizePx;
  if (tiles.targetPx != renderPx || tiles.tileSizePx != tileSizePx || tiles.tileCount != expected ||
      tiles.rates.size() != static_cast<std::size_t>(expected.x) * expected.y)
    return core::fail("GD-SSAO: the given rate tiles cover ", tiles.targetPx.x, "x",
                      tiles.targetPx.y, " px in ", tiles.tileSizePx,
                      " px tiles; the graph renders ", renderPx.x, "x", renderPx.y, " in ",
                      tileSizePx, " px tiles");
  for (std::uint8_t rate : tiles.rates)
    if (!isRate(rate))
      return core::fail("GD-SSAO: a given rate tile has rate ", int(rate), "; expected 1, 2 or 4");
  return {};
}

// The cap on the accumulated samples: the settings', or (0) 4·Nmax in the
// gaze-dependent modes (the periphery's few samples a frame need a long
// memory to stop flickering; the white spot never accumulates) and Nmax in
// full mode. From the mode asked for, so a lost gaze keeps the history's cap.
int temporalCap(const GdSsaoSettings& settings) {
  if (settings.temporal.historySamples > 0) return settings.temporal.historySamples;
  return (isGazeDependent(settings.mode) ? 4 : 1) * settings.foveation.maxSamples;
}

// Nmax, or in full mode with temporal accumulation min(64, max(Nmax, cap)):
// a uniform N below the cap walks a larger kernel over frames.
int kernelSize(const GdSsaoSettings& settings) {
  const int nmax = settings.foveation.maxSamples;
  if (!settings.temporal.enabled || settings.mode != AoMode::full) return nmax;
  return std::min(ao::maxSsaoKernelSize, std::max(nmax, temporalCap(settings)));
}

// The tiles' rates: the caller's, or the gaze's classification (multirate)
// floored at the settings' rate, or every tile at that rate; none at the
// render resolution.
std::optional<foveation::AoRateTiles> planTiles(const GdSsaoInputs& inputs,
                                                const GdSsaoSettings& settings,
                                                const foveation::DisplayGeometry& display,
                                                const AoPlan& plan, glm::ivec2 renderPx) {
  if (inputs.rateTiles) return *inputs.rateTiles;
  if (plan.mode == AoMode::multirate) {
    foveation::AoRateTiles tiles =
        foveation::classifyAoRateTiles(display, plan.gazePx, plan.scale, settings.rateTileSizePx);
    for (std::uint8_t& rate : tiles.rates)
      rate = static_cast<std::uint8_t>(std::max<int>(rate, settings.rate));
    return tiles;
  }
  if (settings.rate != foveation::kAoRateFull)
    return foveation::uniformAoRateTiles(renderPx, settings.rate, settings.rateTileSizePx);
  return std::nullopt;
}

}  // namespace

core::Result<AoPlan> planAo(const GdSsaoInputs& inputs, const GdSsaoSettings& settings,
                            glm::ivec2 renderPx) {
  AoPlan plan;
  const foveation::DisplayGeometry display = inputs.display.withRenderSize(renderPx);
  // A gaze without a finite position is a lost gaze: full quality, never a
  // NaN in the budget. A finite one far off is pulled in (renderableGazePx).
  const std::optional<glm::dvec2> gazePx =
      foveation::renderableGazePx(inputs.gaze.positionPx, display.centrePx());
  const foveation::FoveaAdjustment& adjustment = inputs.gaze.adjustment;
  const bool fallBack = adjustment.fullQuality || (!gazePx && !adjustment.atScreenCentre);
  plan.mode = fallBack && isGazeDependent(settings.mode) ? AoMode::full : settings.mode;
  if (plan.mode == AoMode::off) return plan;
  if (auto ok = checkSettings(inputs, settings, display); !ok) return std::unexpected(ok.error());
  if (inputs.rateTiles)
    if (auto ok = checkGivenTiles(*inputs.rateTiles, renderPx, settings.rateTileSizePx); !ok)
      return std::unexpected(ok.error());

  plan.estimator = settings.estimator;
  if (isGazeDependent(plan.mode)) {
    foveation::FoveationSettings foveation = settings.foveation;
    foveation.scale *= adjustment.scaleMultiplier;
    plan.gazePx = adjustment.atScreenCentre ? display.centrePx() : *gazePx;
    plan.scale = foveation.scale;
    plan.budget = foveation::makeSampleBudget(display, plan.gazePx, foveation);
  }
  plan.rateTiles = planTiles(inputs, settings, display, plan, renderPx);

  // The frame index turns the kernel and noise: the history's with temporal
  // accumulation, else 0 (frame 0's output).
  const std::uint32_t frameIndex = settings.temporal.enabled ? inputs.history->frameIndex() : 0u;
  const int nmax = settings.foveation.maxSamples;
  plan.ssao = {.radiusM = settings.radiusM,
               .biasM = settings.ssao.biasM,
               .biasDepthFactor = settings.ssao.biasDepthFactor,
               .kernelSize = kernelSize(settings),  // the same kernel in every mode
               .sampleCount = nmax,
               .budget = plan.budget,
               .frameIndex = frameIndex};
  plan.gtao = {.radiusM = settings.radiusM,
               .falloffFraction = settings.gtao.falloffFraction,
               .thicknessBlend = settings.gtao.thicknessBlend,
               .thicknessM = settings.gtao.thicknessM,
               .sampleCount = nmax,
               .budget = plan.budget,
               .frameIndex = frameIndex};
  plan.blur = settings.blur;
  plan.blurSettings = settings.blurSettings;
  if (settings.temporal.enabled) {
    plan.temporal = settings.temporal;
    plan.temporal->historySamples = temporalCap(settings);
    // Asked for gaze dependence (even if the lost gaze made it full): N =
    // Nmax is full quality, never accumulated.
    plan.fullQualitySamples = isGazeDependent(settings.mode) ? nmax : 0;
  }
  return plan;
}

}  // namespace fovea::passes
