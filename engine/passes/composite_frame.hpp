#pragma once
// The whole deferred frame as render-graph passes, for `fovea render`, the
// game and the tests:
//
//   gbuffer ─► [ssao ─► bilateral blur] ─► lighting ─► composite ─► display
//
// With AO off no AO pass is added and lighting uses its variant without AO.
// The composite's debug view decides what the graph keeps: 'normals' needs
// only the G-buffer, so compile() culls AO and lighting.
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/bilateral_blur.hpp"
#include "engine/passes/composite.hpp"
#include "engine/passes/gbuffer.hpp"
#include "engine/passes/lighting.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {

// The frame's own AO choice (GD-SSAO's AoMode in gd_ssao.hpp adds 'gaze').
enum class FrameAo { off, full };
const char* frameAoName(FrameAo mode);

struct DeferredFrameSettings {
  FrameAo ao = FrameAo::off;
  GBufferSettings gbuffer;
  SsaoSettings ssao;
  BilateralBlurSettings blur;
  LightingSettings lighting;
  CompositeSettings composite;
};

struct DeferredFrameOutputs {
  GBufferOutputs gbuffer;
  graph::Texture aoRaw;  // before the blur (invalid with AO off)
  graph::Texture ao;     // after the blur (invalid with AO off)
  graph::Texture lit;
  graph::Texture display;  // RGBA8, sRGB-encoded: mark it as output and read it back
};

// Every shader variant of the G-buffer, lighting and composite passes.
std::vector<gpu::ShaderProgramDesc> deferredShaderPrograms();

// `inputs.projection` must be scene::reversedZInfinitePerspective.
core::Result<DeferredFrameOutputs> addDeferredFrame(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GBufferInputs& inputs,
                                                    const SceneLights& lights,
                                                    const DeferredFrameSettings& settings);

}  // namespace fovea::passes
