#pragma once
// One rate's sample grid in multi-rate AO (passes/multirate_ao.hpp): at rate
// r (1, 2 or 4) ceil(size / r) samples, sample (i, j) standing for render
// pixel (r·i + r/2, r·j + r/2) clamped into the image (GL rows), and the
// tiles that say where each rate is computed (shaders/include/ao_rate_tiles.glsl).
#include <string_view>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

struct AoRateGrid {
  graph::Texture tiles;  // R32UI, one foveation::aoRateTileCodes code per tile
  int rate = 1;          // render pixels per sample along each axis: 1, 2 or 4
  int tileSizePx = 16;
};

inline glm::ivec2 aoRateGridSize(glm::ivec2 targetPx, int rate) {
  return (targetPx + (rate - 1)) / rate;
}

inline core::Result<void> checkAoRateGrid(const AoRateGrid& grid, std::string_view pass) {
  if (!grid.tiles.valid()) return core::fail(pass, " needs the rate tiles texture");
  if (grid.rate != 1 && grid.rate != 2 && grid.rate != 4)
    return core::fail(pass, ": rate ", grid.rate, "; expected 1, 2 or 4");
  if (grid.tileSizePx < 12 || grid.tileSizePx % 4 != 0)
    return core::fail(pass, ": tile size ", grid.tileSizePx,
                      " px; expected a multiple of 4, at least 12");
  return {};
}

}  // namespace fovea::passes
