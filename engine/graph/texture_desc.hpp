#pragma once
// How a pass asks for a transient texture: a format and either an absolute
// size or a fraction of the graph's output size.
#include <string>

#include <glm/glm.hpp>

#include "engine/gpu/format.hpp"

namespace fovea::graph {

struct ResolvedTextureDesc {
  int width = 0;
  int height = 0;
  gpu::TextureFormat format = gpu::TextureFormat::rgba8;
  bool operator==(const ResolvedTextureDesc&) const = default;
  auto operator<=>(const ResolvedTextureDesc&) const = default;
  std::string describe() const;
};

struct TextureDesc {
  gpu::TextureFormat format = gpu::TextureFormat::rgba8;
  bool relative = true;        // size = scale × output size (rounded, at least 1)
  glm::vec2 scale{1.0f};       // when relative
  glm::ivec2 absoluteSize{0};  // when not relative

  static TextureDesc sameAsOutput(gpu::TextureFormat format) { return {format, true, {1, 1}, {}}; }
  static TextureDesc fractionOfOutput(gpu::TextureFormat format, float scale) {
    return {format, true, {scale, scale}, {}};
  }
  static TextureDesc absolute(gpu::TextureFormat format, int width, int height) {
    return {format, false, {}, {width, height}};
  }
  ResolvedTextureDesc resolve(glm::ivec2 outputSize) const;
};

}  // namespace fovea::graph
