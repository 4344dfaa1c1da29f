#pragma once
// Multi-rate foveated AO (issue 16, item 1) inside the AO node
// (addGdSsaoPass): the estimator and blur run per screen tile at the rate
// the plan gives it (passes/ao_plan.hpp: the gaze's classification in
// multirate mode, foveation/ao_rate_tiles.hpp, or one rate everywhere),
// each sample with the budget N(E) of the render pixel it stands for; then
// a joint bilateral upsampling brings every tile to the render size.
//
// The passes: "ao rate tiles" (the plan's tiles, uploaded: one R32UI code
// per tile, and the tile lists), then for each rate some tile computes the
// estimator ("ssao rate N" or "gtao rate N") and "ao blur rate N" on that
// rate's grid, and "ao upsample". Each rate is computed over its tiles and
// their neighbours, which holds everything the blur and the upsampling of
// its tiles read, so tile borders need no special case. Where every tile is
// full rate the output equals the render-resolution chain's blurred AO bit
// for bit (the same arithmetic at rate 1).
#include <array>
#include <optional>

#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/passes/ao_plan.hpp"
#include "engine/passes/ao_rate_grid.hpp"

namespace fovea::passes {

struct AoOnRateGridsInputs {
  graph::Texture aoInput;      // the decoded AO input (addAoInputPass)
  glm::mat4 projection{1.0f};  // reversed-Z infinite
  AoRateTileTextures tiles;    // addAoRateTilesPass of the plan's tiles
  std::optional<AoFrameReduction> reduction = std::nullopt;
};

struct AoOnRateGrids {
  graph::Texture ao;  // R16F at the render size
  // Per rate (index 0, 1, 2 for rates 1, 2, 4): the raw and blurred AO on
  // its grid; invalid where no tile computes that rate.
  std::array<graph::Texture, 3> raw, blurred;
};

// The tiles' codes (foveation::aoRateTileCodes, tileCount texels) and the
// lists of tiles each pass covers, as R32UI graph textures uploaded when the
// pass "ao rate tiles" runs.
AoRateTileTextures addAoRateTilesPass(graph::RenderGraph& graph,
                                      const foveation::AoRateTiles& tiles);

// Every program the node may use (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> multiRateAoShaderPrograms();

// The plan's AO on its rate grids (plan.rateTiles must be set).
core::Result<AoOnRateGrids> addAoOnRateGrids(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             const AoPlan& plan, const AoOnRateGridsInputs& inputs);

}  // namespace fovea::passes
