#pragma once
// Physical textures for a graph's transients, pooled across frames by
// descriptor. A texture unused for `retainFrames` frames is freed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/texture_desc.hpp"

namespace fovea::graph {

class TexturePool {
 public:
  explicit TexturePool(int retainFrames = 3) : retainFrames_(retainFrames) {}

  // Starts a frame: releases last frame's textures and frees those unused
  // for retainFrames frames.
  void beginFrame();
  // A texture of this descriptor that no one else holds this frame.
  core::Result<gpu::Texture2D*> acquire(const ResolvedTextureDesc& desc, const std::string& label);

  std::size_t size() const { return entries_.size(); }
  std::uint64_t frame() const { return frame_; }
  int retainFrames() const { return retainFrames_; }

 private:
  struct Entry {
    ResolvedTextureDesc desc;
    std::unique_ptr<gpu::Texture2D> texture;
    std::uint64_t lastUsedFrame = 0;
    bool inUse = false;
  };
  int retainFrames_;
  std::uint64_t frame_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace fovea::graph
