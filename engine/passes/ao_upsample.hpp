#pragma once
// Multi-rate AO's last pass (shaders/ao_upsample.frag): the AO at the render
// size from the blurred AO of each tile's rate. Full-rate tiles copy the
// full-rate AO; half- and quarter-rate pixels are upsampled joint-bilaterally
// (bilinear weights times the bilateral blur's depth and normal weights,
// against the pixel's own depth and normal), so nothing bleeds across depth
// edges.
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/bilateral_blur.hpp"

namespace fovea::passes {

struct AoUpsampleInputs {
  graph::Texture aoInput;  // RGBA32F decoded AO input at the render size
  graph::Texture tiles;    // R32UI codes (foveation::aoRateTileCodes)
  int tileSizePx = 16;
  // R16F AO on each rate's grid (ao_rate_grid.hpp); a rate no tile has may
  // be left out.
  graph::Texture fullRate, halfRate, quarterRate;
  glm::mat4 projection{1.0f};
};

gpu::ShaderProgramDesc aoUpsampleProgram();

// The thresholds are the bilateral blur's (the same surfaces are "one").
// Named "ao upsample"; its output "ao" (R16F at the render size).
core::Result<graph::Texture> addAoUpsamplePass(graph::RenderGraph& graph,
                                               gpu::ShaderLibrary& shaders,
                                               const AoUpsampleInputs& inputs,
                                               const BilateralBlurSettings& settings = {});

}  // namespace fovea::passes
