#include "engine/passes/ao_rate_grid.hpp"

#include <algorithm>

#include "engine/gpu/gl.hpp"

namespace fovea::passes {

void drawAoRateTileRuns(const graph::PassResources& resources, const AoRateTileRuns& runs, int rate,
                        glm::ivec2 renderSizePx, int tileSizePx) {
  // As shaders/include/ao_rate_tiles.glsl lays the grid: from the top-left,
  // tile size / rate samples a tile; GL rows count from the bottom.
  const glm::ivec2 grid = aoRateGridSize(renderSizePx, rate);
  const int perTile = tileSizePx / rate;
  glEnable(GL_SCISSOR_TEST);
  for (const AoRateTileRun& run : runs) {
    const int x0 = run.firstTile.x * perTile;
    const int x1 = std::min((run.firstTile.x + run.count) * perTile, grid.x);
    const int top = run.firstTile.y * perTile;
    const int bottom = std::min(top + perTile, grid.y);
    glScissor(x0, grid.y - bottom, x1 - x0, bottom - top);
    resources.drawFullscreenTriangle();
  }
  glDisable(GL_SCISSOR_TEST);
}

std::string aoRateSuffix(const std::optional<AoRateGrid>& grid) {
  return grid ? " rate " + std::to_string(grid->rate) : "";
}

graph::TextureDesc aoRawTextureDesc(glm::ivec2 renderSizePx,
                                    const std::optional<AoRateGrid>& grid) {
  if (!grid) return graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f);
  const glm::ivec2 size = aoRateGridSize(renderSizePx, grid->rate);
  return graph::TextureDesc::absolute(gpu::TextureFormat::r16f, size.x, size.y);
}

void drawAoOnGrid(const graph::PassResources& resources, const std::optional<AoRateGrid>& grid,
                  glm::ivec2 renderSizePx) {
  if (!grid) {
    resources.drawFullscreenTriangle();
    return;
  }
  // Only the runs of tiles that compute this rate.
  drawAoRateTileRuns(resources, grid->runs(), grid->rate, renderSizePx, grid->tiles.tileSizePx);
}

}  // namespace fovea::passes
