#pragma once
// Gaze-aware temporal accumulation of AO (issue 16, item 2;
// shaders/ao_temporal.frag). Estimator-agnostic: it runs at the END of the
// AO chain, on the final full-resolution AO (after the blur in gaze/full
// mode, after "ao upsample" in multi-rate mode), and needs only that AO, the
// decoded AO input (passes/ao_input.hpp) and this frame's per-pixel count N.
//
// The rule, per pixel (n = this frame's N at the pixel, ≥ 1; cap =
// historySamples, 0: Nmax of the budget, or sampleCount when uniform):
//   1. Reproject: the pixel's view position (its view z from the AO input) is
//      taken through this frame's view⁻¹ and last frame's view into last
//      frame's view space and projected with the (unchanged) projection; the
//      history is read at the NEAREST texel (no bilinear: resampling would
//      blur the history frame after frame, and a static camera lands exactly
//      on the pixel it left, so it accumulates without drift).
//   2. Reject (w = 0) when: no valid history (first frame, after
//      AoHistory::reset() = camera cut, a size or projection change); the
//      reprojected point is behind the eye or off-screen; either texel is sky;
//      last frame's view z there differs from the reprojected z by more than
//      depthTolerance × |z|; the normals' dot (this frame's turned into last
//      frame's view) is below normalCosMin; the stored history is not finite;
//      or the budget ROSE since last frame: n > last frame's n at the
//      reprojected texel, or (multi-rate) the tile's rate became finer. So the
//      new fovea after a saccade gets exactly this frame's full-budget AO.
//   3. w = clamp(min(h, cap − n), 0, ∞), h = the accumulated count there;
//      w = 0 also where n ≥ fullQualitySamples (the gaze modes pass Nmax).
//   4. ao = (w == 0) ? current (copied, bit for bit)
//                    : (history·w + current·n) / (w + n);  new count = w + n.
// Where n ≥ cap, or n ≥ fullQualitySamples (N = Nmax: the white spot) w is
// always 0: there is never accumulation there, while the periphery may
// accumulate up to a cap above Nmax. The count never exceeds max(cap, n),
// so the history is an exponential average with weight n / cap per frame.
// Animated objects carry no motion vectors here: where they move, the depth
// and normal test rejects their history (they get this frame's AO).
//
// The history keeps the blended AO in 32-bit float (the output is R16F), so
// rounding does not accumulate over frames.
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/history.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {

// Caller-owned, lives across frames: a graph::History of two layers, the
// accumulation (RGBA32F: AO, accumulated count, that frame's n, that
// frame's rate) and a copy of that frame's AO input (RGBA16F: view normal,
// view z; half's 2^-11 relative precision is far inside the 2 % depth
// tolerance, and halves the copy's bandwidth) for rejection, in two slots
// the graph swaps after each frame whose temporal pass ran; and the view
// and projection of the frame the content holds, recorded then. One
// history per view (eye, viewport); one addAoTemporalPass per graph.
class AoHistory {
 public:
  static constexpr std::size_t accumulationLayer = 0, geometryLayer = 1;
  AoHistory();

  // A camera cut: the next frame keeps no history anywhere.
  void reset() { frames_.reset(); }
  bool valid() const { return frames_.valid(); }
  glm::ivec2 size() const { return frames_.size(); }
  // Frames accumulated since the history was made (for SsaoSettings::frameIndex).
  std::uint32_t frameIndex() const { return frames_.frameIndex(); }

  // For the passes: the textures, and the camera of the frame they hold.
  graph::History& frames() { return frames_; }
  const glm::mat4& lastView() const { return view_; }
  // Last frame's content is there and was made with this projection.
  bool usableWith(const glm::mat4& projection) const {
    return valid() && projection_ == projection;
  }
  // What the graph calls when it advances the history after a frame made
  // with this camera (graph::PassBuilder::writeHistory's onAdvance).
  std::function<void()> recordCamera(const glm::mat4& view, const glm::mat4& projection);

 private:
  graph::History frames_;
  glm::mat4 view_{1.0f}, projection_{1.0f};
};

struct AoTemporalSettings {
  bool enabled = false;    // false: addAoTemporalPass adds nothing and returns the AO as it is
  int historySamples = 0;  // the cap on the accumulated count; 0: Nmax
  float depthTolerance = 0.02f;  // |z_prev − z_reprojected| / |z_reprojected| above this rejects
  float normalCosMin = 0.9f;     // cos of the largest normal change kept (≈ 25.8°)
  // Per-frame work reduction (≥ 1; 1: off). With d > 1, addAoReprojectPass
  // runs before the estimator and writes each pixel's reprojected count h
  // (0 where rejected); where n < cap and h ≥ cap − n the SSAO variant
  // (SsaoInputs::reduction) takes max(1, ceil(n / d)) samples, and the blend
  // weights the frame by the count it took (w = min(h, cap − used), count
  // w + used; the budget-rise test still compares n).
  int frameSampleDivisor = 1;
};

struct AoTemporalInputs {
  graph::Texture ao;           // R16F final AO at the render size
  graph::Texture aoInput;      // RGBA32F decoded AO input (addAoInputPass)
  glm::mat4 projection{1.0f};  // reversed-Z infinite, as the AO input was decoded with
  glm::mat4 view{1.0f};        // world → view, this frame
  // This frame's N per pixel; none: every pixel sampleCount.
  std::optional<foveation::SampleBudget> budget;
  int sampleCount = 32;
  // Multi-rate AO: the R32UI tile codes (ao_rate_tiles.glsl) and their tile
  // size; a tile whose rate became finer counts as a budget rise.
  graph::Texture rateTiles;
  int rateTileSizePx = 16;
  // frameSampleDivisor > 1: addAoReprojectPass's output for this frame.
  graph::Texture historyCount;
  // n at or above which a pixel never accumulates nor takes fewer samples
  // (the gaze modes pass Nmax: their white spot is this frame's AO, bit for
  // bit, even with a cap above Nmax); 0: the cap.
  int fullQualitySamples = 0;
};

struct AoTemporalOutputs {
  graph::Texture ao;      // R16F accumulated AO ("ao temporal")
  graph::Texture weight;  // R16F min(1, new count / cap), for a debug view
};

gpu::ShaderProgramDesc aoTemporalProgram(bool rateTiles, bool frameSamples = false);
gpu::ShaderProgramDesc aoReprojectProgram(bool rateTiles);

// The cap on the accumulated count: historySamples, or Nmax when 0.
int aoTemporalCap(const AoTemporalInputs& inputs, const AoTemporalSettings& settings);

// Named "ao reproject"; its output "ao history count" (R16F, the accumulated
// count h of each pixel's reprojected history, 0 where rejected), for
// SsaoInputs::reduction. inputs.ao is not read. Fails as addAoTemporalPass,
// and when settings.frameSampleDivisor < 2. Call before addAoTemporalPass
// in the same frame; it does not advance the history.
core::Result<graph::Texture> addAoReprojectPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const AoTemporalInputs& inputs,
                                                const AoTemporalSettings& settings,
                                                AoHistory& history);
// What the estimator needs for the reduction, from the reproject pass's output.
AoFrameReduction aoFrameReduction(graph::Texture historyCount, const AoTemporalInputs& inputs,
                                  const AoTemporalSettings& settings);

// Named "ao temporal". Disabled: {inputs.ao, invalid}. Fails on empty
// handles, a projection that is not reversed-Z infinite, a non-finite view,
// bad settings (cap < 0, tolerance not > 0, cos outside [-1, 1], divisor
// < 1, divisor > 1 without inputs.historyCount) or a shader
// that does not compile. The graph (re)makes the history's textures when the size
// changes; the graph advances the history (slot, frame index, then view and
// projection) at the end of a frame in which the pass ran, and culls the
// pass (and with it the reprojection) when no one needs its AO.
core::Result<AoTemporalOutputs> addAoTemporalPass(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders,
                                                  const AoTemporalInputs& inputs,
                                                  const AoTemporalSettings& settings,
                                                  AoHistory& history);

}  // namespace fovea::passes
