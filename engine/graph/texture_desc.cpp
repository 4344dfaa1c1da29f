#include "engine/graph/texture_desc.hpp"

#include <algorithm>
#include <cmath>

#include "engine/core/result.hpp"

namespace fovea::graph {

std::string ResolvedTextureDesc::describe() const {
  return core::concat(width, "x", height, " ", gpu::formatInfo(format).name);
}

ResolvedTextureDesc TextureDesc::resolve(glm::ivec2 outputSize) const {
  if (!relative) return {absoluteSize.x, absoluteSize.y, format};
  // A fraction of a non-empty output is never smaller than one texel; an
  // empty output or a zero scale stays empty so that compile() reports it.
  auto scaled = [](int size, float factor) {
    if (size <= 0 || !(factor > 0.0f)) return 0;
    return std::max(1, static_cast<int>(std::lround(static_cast<double>(size) * factor)));
  };
  return {scaled(outputSize.x, scale.x), scaled(outputSize.y, scale.y), format};
}

}  // namespace fovea::graph
