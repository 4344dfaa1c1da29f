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

}  // namespace fovea::passes
