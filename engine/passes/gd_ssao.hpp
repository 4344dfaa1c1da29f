#pragma once
// GD-SSAO as one render-graph node (paper Sect. 3): normal-oriented SSAO in
// which each pixel uses the first N(E) samples of the kernel, N(E) from the
// gaze-dependent CSF (engine/foveation), followed by the bilateral blur.
//
//   auto ao = passes::addGdSsaoPass(graph, shaders,
//                 {depth, normals, projection, tracker.update(now), display}, settings);
//
// Inside the region where N(E) = Nmax the raw AO equals full-frame SSAO
// with Nmax samples bit for bit: the same program (full mode's budget is
// uniform), the same kernel (kernelSize = Nmax), the same noise. An engine
// that has its own depth and normals imports them into the graph and calls
// this; the node decodes them once (addAoInputPass) for SSAO and the blur.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "engine/ao/ao_choice.hpp"
#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/foveation/fovea_gaze.hpp"
#include "engine/foveation/gd_csf.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/passes/ao_temporal.hpp"
#include "engine/passes/bilateral_blur.hpp"
#include "engine/passes/gtao.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {

// off: no AO (the caller's lighting reads none, so the graph culls it);
// full: every pixel Nmax samples (the paper's reference); gaze: GD-SSAO;
// multirate: GD-SSAO's budget on screen tiles computed at the rate the eye
// needs there (full, half or quarter resolution) and upsampled
// (passes/multirate_ao.hpp; issue 16). gaze and multirate are the
// gaze-dependent modes: a lost gaze makes either full.
enum class AoMode { off, full, gaze, multirate };
const char* aoModeName(AoMode mode);
std::optional<AoMode> parseAoMode(std::string_view name);  // "off", "full", "gaze", "multirate"
// Every mode's name, joined by `separator` ("off|full|gaze|multirate").
std::string aoModeNames(std::string_view separator);
bool isGazeDependent(AoMode mode);  // gaze or multirate

// What estimates the AO under the budget (hemisphere = addSsaoPass, gtao =
// addGtaoPass; both read the same AO input and feed the same blur), its
// names and its default: engine/ao/ao_choice.hpp, which scene files and the
// command lines read too.
using ao::AoEstimator;
using ao::aoEstimatorName;
using ao::defaultAoEstimator;
using ao::parseAoEstimator;

struct GdSsaoInputs {
  graph::Texture depth;
  graph::Texture normals;
  glm::mat4 projection{1.0f};
  // Where the viewer looks and the widening or fallback in force, as
  // gaze::GazeTracker made it (a fixed point: just positionPx).
  foveation::FoveaGaze gaze;
  foveation::DisplayGeometry display;  // its render size is taken from the graph
  // Temporal accumulation (GdSsaoSettings::temporal) only: the camera this
  // frame (world → view) and the caller's history of this view, which must
  // outlive the graph's execution. Left out otherwise.
  glm::mat4 view{1.0f};
  AoHistory* history = nullptr;
  // These tiles' rates instead of the ones the mode and rate make (tests, a
  // caller's own plan; issue 28's per-tile plan from another pass). They
  // must cover the render size in rateTileSizePx tiles, and the rate must
  // be 1. The budget still follows the mode. Must outlive the call only.
  const foveation::AoRateTiles* rateTiles = nullptr;
};

struct GdSsaoSettings {
  AoMode mode = AoMode::gaze;
  AoEstimator estimator = defaultAoEstimator;
  foveation::FoveationSettings foveation;  // Nmin, Nmax (= kernel size), s
  // The AO radius of either estimator (and of the ray-traced reference the
  // bench measures against), metres: it overrides ssao.radiusM and
  // gtao.radiusM.
  float radiusM = 0.5f;
  // The exponent the lighting pass applies where it consumes the AO
  // (ambient · AO^intensity; passes/lighting.hpp): 1 = as estimated, 0 = no
  // AO; finite and >= 0 (ao::checkAoIntensity). The AO textures the node
  // outputs stay the estimator's, comparable with ray-traced AO.
  float intensity = 1.0f;
  // The estimators' tuning knobs; the node decides their radius (radiusM),
  // kernel, sample count, budget and frame index (passes/ao_plan.hpp).
  SsaoTuning ssao;
  GtaoTuning gtao;
  bool blur = true;
  BilateralBlurSettings blurSettings;
  // On rate grids (multirate, a rate above 1, given tiles): the side of a rate tile, px (a multiple
  // of 16).
  int rateTileSizePx = foveation::kAoRateTileSizePx;
  // The finest rate any tile computes at, in render pixels per sample along
  // each axis: 1 (the render resolution), 2 or 4. In full and gaze mode
  // every tile takes it (full mode at 2: the uniform half-resolution
  // alternative the bench compares the gaze modes with; gaze mode at 2:
  // N(E) on the half-resolution grid); in multirate mode a tile the gaze
  // gives a finer rate takes this one. Above 1 the AO is computed on rate
  // grids and brought back by the joint bilateral upsampling.
  int rate = 1;
  // Temporal accumulation at the end of the chain (passes/ao_temporal.hpp,
  // the rule there), in every mode. With it each frame's SSAO turns its
  // kernel and noise by the history's frame index where a pixel's N is below
  // the kernel (SsaoSettings::frameIndex; GTAO its frameIndex). The cap
  // (historySamples 0: 4·Nmax in the gaze-dependent modes,
  // Nmax in full mode): in the gaze-dependent modes pixels at N = Nmax never
  // accumulate (the white spot stays full mode's), the periphery up to the
  // cap; in full mode the kernel holds min(64, max(Nmax, cap)) samples
  // (AoPlan::ssao), so a uniform N below the cap walks a larger kernel over
  // frames (the uniform temporal alternative). A frame sample divisor above
  // 1 works with either estimator, in every mode and at every rate. Needs
  // GdSsaoInputs::history.
  AoTemporalSettings temporal;
};

struct GdSsaoOutputs {
  graph::Texture ao;  // blurred (or raw when blur is off); invalid when mode is off
  // Before the blur, at the render size; invalid where the AO is computed on
  // rate grids (multirate, rate > 1: the raw AO exists only per rate).
  graph::Texture aoRaw;
  // On rate grids: each rate's raw AO on its grid (index 0, 1, 2 for rates
  // 1, 2, 4; invalid where no tile computes it).
  std::array<graph::Texture, 3> rawPerRate;
  graph::Texture aoInput;  // the decoded AO input both read (addAoInputPass)
  graph::Texture samples;  // R32UI N(E) per pixel; gaze-dependent modes only (culled unless used)
  // On rate grids: the R32UI rate code per tile (the rate view reads it) and
  // the tile size; invalid otherwise.
  graph::Texture rateTiles;
  int rateTileSizePx = 0;
  foveation::AoRateTiles rateTileClasses;  // on rate grids: each tile's rate, as the CPU chose
  // With temporal accumulation: min(1, accumulated count / cap) per pixel
  // (R16F, the history-weight view); `ao` is then the accumulated AO.
  graph::Texture historyWeight;
  int temporalCap = 0;  // with temporal accumulation: the cap on the accumulated count in force
  // With temporal accumulation and a frame sample divisor above 1: each
  // pixel's reprojected history count (addAoReprojectPass), which the SSAO
  // read to take fewer samples; invalid otherwise.
  graph::Texture historyCount;
  AoMode effectiveMode = AoMode::off;  // after the gaze's full-quality fallback
  foveation::SampleBudget budget;      // gaze mode: what the frame used
};

// The AO chain's time in a frame: the passes addGdSsaoPass adds in any mode
// (the AO input, the estimator (SSAO or GTAO) and the blur; on rate grids
// the rate tiles, each rate's SSAO and blur and the upsampling; with
// temporal accumulation the reprojection and the blend), summed; none when
// the frame ran none of them. Summed by the passes' kind tags
// (graph::PassKind, every ao* kind), not by their names.
std::optional<double> aoChainMs(const gpu::FrameTimings& timings);
// The render-graph pass an estimator runs as at the render resolution
// ("ssao", "gtao": a name for people), and the time of the estimator passes
// a frame ran (PassKind::aoEstimator; on rate grids every rate's, summed).
const char* aoEstimatorPassName(AoEstimator estimator);
std::optional<double> aoEstimatorMs(const gpu::FrameTimings& timings);
// The blur's time in a frame (PassKind::aoBlur; on rate grids every rate's, summed).
std::optional<double> aoBlurMs(const gpu::FrameTimings& timings);

// What a scene file or a command line chose (ao::AoChoice), over `settings`:
// each value given replaces the setting, the others stay. Programs apply
// the scene's choice, then the command line's.
void applyAoChoice(GdSsaoSettings& settings, const ao::AoChoice& choice);

core::Result<GdSsaoOutputs> addGdSsaoPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          const GdSsaoInputs& inputs,
                                          const GdSsaoSettings& settings);

}  // namespace fovea::passes
