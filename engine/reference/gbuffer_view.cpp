#include "engine/reference/gbuffer_view.hpp"

namespace fovea::reference {

core::Result<void> checkGBufferView(const GBufferView& g) {
  if (g.size.x < 1 || g.size.y < 1)
    return core::fail("G-buffer size ", g.size.x, "x", g.size.y, " is empty");
  const auto pixels = static_cast<std::size_t>(g.size.x) * static_cast<std::size_t>(g.size.y);
  if (g.depth.size() != pixels)
    return core::fail("G-buffer depth holds ", g.depth.size(), " values, expected ", pixels);
  if (g.normals.size() != pixels)
    return core::fail("G-buffer normals hold ", g.normals.size(), " values, expected ", pixels);
  return {};
}

}  // namespace fovea::reference
