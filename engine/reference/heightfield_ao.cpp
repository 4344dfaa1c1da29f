// TEMP stub (drop at merge): the real reference::heightfieldAo is being
// written on another branch. This one returns all-ones (every pixel open)
// and says so loudly on stderr, so that `fovea bench` builds and runs with
// the screen-space ground truth in its reference list before it lands.
#include "engine/reference/heightfield_ao.hpp"

#include <cstdio>

namespace fovea::reference {

core::Result<std::vector<double>> heightfieldAo(const GBufferView& gbuffer, const glm::mat4&,
                                                const HeightfieldAoSettings&,
                                                const AoProgress& progress) {
  std::fprintf(stderr,
               "WARNING: reference::heightfieldAo is a TEMP stub returning all-ones: the "
               "screen-space ground truth figures are NOT measured\n");
  const auto pixels =
      static_cast<std::size_t>(gbuffer.size.x) * static_cast<std::size_t>(gbuffer.size.y);
  if (progress) progress(pixels, pixels);
  return std::vector<double>(pixels, 1.0);
}

}  // namespace fovea::reference
