#pragma once
// The foundation's demo frame as two render-graph passes: an analytic scene
// in HDR, then a tone map into an 8-bit target. It stands until the deferred
// pipeline exists and shows the graph end to end (tools/demo.sh).
#include <vector>

#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> demoFrameShaderPrograms();

struct DemoFrameOutputs {
  graph::Texture hdr;
  graph::Texture display;  // RGBA8, sRGB-encoded values
};

// The programs come from `shaders` (compiled on first use); the error says
// which shader failed.
core::Result<DemoFrameOutputs> addDemoFramePasses(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders, float exposure);

}  // namespace fovea::passes
