#pragma once
// Physical buffers for a graph's transient buffers, pooled across frames by
// size as the TexturePool pools textures. Every pooled buffer has dynamic
// storage, so that a buffer the graph uploads (RenderGraph::uploadBuffer)
// can reuse one. A buffer unused for `retainFrames` frames is freed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/gpu/buffer.hpp"
#include "engine/graph/buffer_desc.hpp"

namespace fovea::graph {

class BufferPool {
 public:
  explicit BufferPool(int retainFrames = 3) : retainFrames_(retainFrames) {}

  // Starts a frame: releases last frame's buffers and frees those unused
  // for retainFrames frames.
  void beginFrame();
  // A buffer of this size that no one else holds this frame. Its content is
  // whatever an earlier user left: a pass reads only what it wrote.
  gpu::Buffer* acquire(const BufferDesc& desc, const std::string& label);

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    BufferDesc desc;
    std::unique_ptr<gpu::Buffer> buffer;
    std::uint64_t lastUsedFrame = 0;
    bool inUse = false;
  };
  int retainFrames_;
  std::uint64_t frame_ = 0;
  std::vector<Entry> entries_;
};

}  // namespace fovea::graph
