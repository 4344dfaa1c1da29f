#pragma once
// Multi-rate foveated AO (issue 16, item 1) as one render-graph node: the
// GD-SSAO estimator and blur run per screen tile at the rate the viewer's
// eye needs there (full, half or quarter resolution; the tiles come from
// foveation/ao_rate_tiles.hpp), each sample with the model's budget N(E) of
// the render pixel it stands for; then a joint bilateral upsampling brings
// every tile to the render size.
//
//   auto ao = passes::addMultiRateAoPass(graph, shaders,
//                 {depth, normals, projection, tracker.update(now), display}, settings);
//
// The passes: "ao rate tiles" (the CPU classification, uploaded: one R32UI
// code per tile), "ao input", then for each rate some tile computes
// "ssao rate N" and "ao blur rate N" on that rate's grid, and "ao upsample".
// Each rate is computed over its tiles and their neighbours, which holds
// everything the blur and the upsampling of its tiles read, so tile borders
// need no special case. Where every tile is full rate the output equals
// addGdSsaoPass's blurred AO bit for bit (the same arithmetic at rate 1).
#include <array>
#include <optional>

#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/passes/ao_rate_grid.hpp"
#include "engine/passes/gd_ssao.hpp"

namespace fovea::passes {

struct MultiRateAoSettings {
  // The estimator (hemisphere only, for now), its budget and radius, the
  // blur (also the upsampling's depth and normal thresholds). mode: gaze
  // or multirate (the same here) classifies the tiles from the gaze; full
  // runs every tile at full rate with Nmax samples; off adds nothing. A lost
  // gaze falls back as gaze mode does (full quality: every tile full rate).
  // ao.rateTileSizePx and ao.uniformRate are not read here (addGdSsaoPass
  // turns them into tileSizePx and tiles).
  GdSsaoSettings ao;
  int tileSizePx = foveation::kAoRateTileSizePx;
  // These tiles instead of the gaze's (tests, uniform alternatives); they
  // must cover the graph's output size with tileSizePx tiles.
  std::optional<foveation::AoRateTiles> tiles;
};

struct MultiRateAoOutputs {
  graph::Texture ao;         // R16F at the render size; invalid when mode is off
  graph::Texture aoInput;    // the decoded AO input (addAoInputPass)
  AoRateTileTextures tiles;  // the tile codes (the rate view reads them) and lists
  // Per rate (index 0, 1, 2 for rates 1, 2, 4): the raw and blurred AO on
  // its grid; invalid where no tile computes that rate.
  std::array<graph::Texture, 3> raw, blurred;
  foveation::AoRateTiles rateTiles;  // what the frame used
  AoMode effectiveMode = AoMode::off;
  foveation::SampleBudget budget;  // gaze mode: the budget the samples used
};

// The tiles' codes (foveation::aoRateTileCodes, tileCount texels) and the
// lists of tiles each pass covers, as R32UI graph textures uploaded when the
// pass "ao rate tiles" runs.
AoRateTileTextures addAoRateTilesPass(graph::RenderGraph& graph,
                                      const foveation::AoRateTiles& tiles);

// Every program the node may use (for the shader catalogue).
std::vector<gpu::ShaderProgramDesc> multiRateAoShaderPrograms();

core::Result<MultiRateAoOutputs> addMultiRateAoPass(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GdSsaoInputs& inputs,
                                                    const MultiRateAoSettings& settings);

}  // namespace fovea::passes
