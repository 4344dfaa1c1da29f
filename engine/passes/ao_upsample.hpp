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
#include "engine/passes/ao_rate_grid.hpp"
#include "engine/passes/bilateral_blur.hpp"

namespace fovea::passes {

struct AoUpsampleInputs {
  graph::Texture aoInput;    // RGBA32F decoded AO input at the render size
  AoRateTileTextures tiles;  // addAoRateTilesPass
  // R16F AO on each rate's grid (ao_rate_grid.hpp); a rate no tile has may
  // be left out.
  graph::Texture fullRate, halfRate, quarterRate;
  glm::mat4 projection{1.0f};
};

// The variant for the tiles of `rate` (1: a copy), `blend`: next to a finer tile.
gpu::ShaderProgramDesc aoUpsampleProgram(int rate, bool blend);

// The thresholds are the bilateral blur's (the same surfaces are "one").
// Named "ao upsample"; its output "ao" (R16F at the render size). Each
// kind of tile (rate, and whether it blends) is one instanced draw of its
// tiles' quads.
core::Result<graph::Texture> addAoUpsamplePass(graph::RenderGraph& graph,
                                               gpu::ShaderLibrary& shaders,
                                               const AoUpsampleInputs& inputs,
                                               const BilateralBlurSettings& settings = {});

}  // namespace fovea::passes
