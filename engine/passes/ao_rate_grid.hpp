#pragma once
// One rate's sample grid in multi-rate AO (passes/multirate_ao.hpp): at rate
// r (1, 2 or 4) ceil(size / r) samples, sample (i, j) standing for render
// pixel (r·i + r/2, r·j + r/2) clamped into the image (GL rows); the tiles'
// codes, and the lists of tiles each pass draws or dispatches over
// (shaders/include/ao_rate_tiles.glsl).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

// Texels a row of the tile-list texture (the 7680 × 4320 target's 129,600
// tiles fit 127 rows).
inline constexpr int kAoRateTileListWidth = 1024;

// A run of entries in the tile-list texture.
struct AoRateTileList {
  int offset = 0;
  int count = 0;
};

// Tiles firstTile.x .. firstTile.x + count - 1 of tile row firstTile.y
// (rows from the top): what a fragment pass draws as one scissored
// fullscreen triangle. Not a quad per tile: llvmpipe shades the 4 × 4 blocks
// a quad's diagonal crosses twice, and small triangles cost setup each.
struct AoRateTileRun {
  glm::ivec2 firstTile{0};
  int count = 0;
};
using AoRateTileRuns = std::vector<AoRateTileRun>;

// What addAoRateTilesPass uploads. Index 0, 1, 2: rate 1, 2, 4.
struct AoRateTileTextures {
  graph::Texture codes;  // R32UI, one foveation::aoRateTileCodes code per tile
  graph::Texture lists;  // R32UI, kAoRateTileListWidth wide: tx | ty << 16 per entry
  int tileSizePx = 16;
  std::array<AoRateTileList, 3> computed{};  // tiles that compute the rate
  // The same tiles as runs (fragment passes), and the tiles of each rate
  // with no finer neighbour and next to one (the upsampling's variants).
  std::array<AoRateTileRuns, 3> computedRuns{}, plainRuns{}, blendedRuns{};
};

struct AoRateGrid {
  AoRateTileTextures tiles;
  int rate = 1;  // render pixels per sample along each axis: 1, 2 or 4
  int level() const { return rate == 1 ? 0 : rate == 2 ? 1 : 2; }
  // The tiles this pass covers.
  AoRateTileList list() const { return tiles.computed[static_cast<std::size_t>(level())]; }
  const AoRateTileRuns& runs() const {
    return tiles.computedRuns[static_cast<std::size_t>(level())];
  }
};

// Draws the bound program's fullscreen triangle once per run, scissored to
// the run's samples on the grid of `rate` (the bound framebuffer's), then
// turns the scissor test off again.
void drawAoRateTileRuns(const graph::PassResources& resources, const AoRateTileRuns& runs, int rate,
                        glm::ivec2 renderSizePx, int tileSizePx);

// What the estimator passes (SSAO, GTAO) share about where they run: at the
// render size, or on `grid`'s rate grid (none: the render size). The pass's
// name suffix (" rate N" or none), its raw AO's texture (R16F), and the draw
// of the bound program (the fullscreen triangle, or the grid's runs).
std::string aoRateSuffix(const std::optional<AoRateGrid>& grid);
graph::TextureDesc aoRawTextureDesc(glm::ivec2 renderSizePx, const std::optional<AoRateGrid>& grid);
void drawAoOnGrid(const graph::PassResources& resources, const std::optional<AoRateGrid>& grid,
                  glm::ivec2 renderSizePx);

inline glm::ivec2 aoRateGridSize(glm::ivec2 targetPx, int rate) {
  return (targetPx + (rate - 1)) / rate;
}

inline core::Result<void> checkAoRateGrid(const AoRateGrid& grid, std::string_view pass) {
  if (!grid.tiles.codes.valid() || !grid.tiles.lists.valid())
    return core::fail(pass, " needs the rate tiles' textures");
  if (grid.rate != 1 && grid.rate != 2 && grid.rate != 4)
    return core::fail(pass, ": rate ", grid.rate, "; expected 1, 2 or 4");
  // Whole 4 × 4 blocks of quarter-rate samples per tile (the blur's groups).
  if (grid.tiles.tileSizePx < 16 || grid.tiles.tileSizePx % 16 != 0)
    return core::fail(pass, ": tile size ", grid.tiles.tileSizePx,
                      " px; expected a multiple of 16");
  return {};
}

// The uniforms of ao_rate_tiles.glsl's tile lists, for `list`.
inline void setAoRateTileListUniforms(const gpu::Program& program, int tileSizePx,
                                      AoRateTileList list) {
  program.set("aoRateTileSizePx", tileSizePx);
  program.set("aoRateTileListWidth", kAoRateTileListWidth);
  program.set("aoRateTileListOffset", list.offset);
}

}  // namespace fovea::passes
