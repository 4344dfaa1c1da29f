#pragma once
// The whole deferred frame as render-graph passes, for `fovea render`, the
// game and the tests:
//
//   gbuffer ─► [GD-SSAO or full SSAO ─► bilateral blur] ─► lighting ─► composite ─► display
//
// AO comes from addGdSsaoPass (gd_ssao.hpp) in any of its modes. With AO off
// no AO pass is added and lighting uses its variant without AO.
// The composite's debug view decides what the frame holds: only 'final'
// adds lighting (and, with point lights, its light-culling pass); the
// G-buffer writes albedo and specular only for the views that read them
// (GBufferTargets), and compile() culls the rest ('normals' culls AO).
// Programs that show another picture (the foveation views) pick a view that
// reads no material, e.g. 'ao'.
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/composite.hpp"
#include "engine/passes/gbuffer.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/passes/lighting.hpp"

namespace fovea::passes {

inline GdSsaoSettings offAo() {
  GdSsaoSettings settings;
  settings.mode = AoMode::off;
  return settings;
}

struct DeferredFrameSettings {
  GdSsaoSettings ao = offAo();         // mode, Nmin/Nmax/s, SSAO radius and bias, blur
  foveation::FoveaGaze gaze;           // for the gaze-dependent modes (see GdSsaoInputs)
  foveation::DisplayGeometry display;  // the viewer's display; render size from the graph
  GBufferSettings gbuffer;             // targets: narrowed to what `composite.view` reads
  LightingSettings lighting;
  CompositeSettings composite;
  // With ao.temporal enabled: the caller's AO history of this view, kept
  // from frame to frame (GdSsaoInputs::history).
  AoHistory* aoHistory = nullptr;
};

struct DeferredFrameOutputs {
  GBufferOutputs gbuffer;
  graph::Texture aoRaw;      // before the blur (invalid with AO off or on rate grids)
  graph::Texture ao;         // after the blur (invalid with AO off)
  graph::Texture samples;    // N(E) per pixel, R32UI (gaze-dependent modes only)
  graph::Texture rateTiles;  // on rate grids: the rate code per tile (GdSsaoOutputs)
  int rateTileSizePx = 0;
  foveation::AoRateTiles rateTileClasses;
  graph::Texture aoHistoryWeight;  // with temporal accumulation: the history-weight view's input
  int aoTemporalCap = 0;           // with temporal accumulation: the cap in force
  AoMode effectiveAo = AoMode::off;
  foveation::SampleBudget budget;  // gaze-dependent modes
  graph::Texture lit;              // the final view only
  graph::Texture exposure;         // final view, automatic exposure: 1 × 1 R32F
  LightTiles lightTiles;           // the light-culling pass's lists (counts invalid without it)
  graph::Texture display;          // RGBA8, sRGB-encoded: mark it as output and read it back
};

// Every shader variant of the G-buffer, lighting (with light culling) and composite passes.
std::vector<gpu::ShaderProgramDesc> deferredShaderPrograms();

// `inputs.projection` must be scene::reversedZInfinitePerspective.
core::Result<DeferredFrameOutputs> addDeferredFrame(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GBufferInputs& inputs,
                                                    const render::SceneLights& lights,
                                                    const DeferredFrameSettings& settings);

}  // namespace fovea::passes
