#include "engine/graph/buffer_pool.hpp"

#include "engine/gpu/debug.hpp"

namespace fovea::graph {

void BufferPool::beginFrame() {
  ++frame_;
  std::erase_if(entries_, [&](Entry& entry) {
    entry.inUse = false;
    return frame_ - entry.lastUsedFrame > static_cast<std::uint64_t>(retainFrames_);
  });
}

gpu::Buffer* BufferPool::acquire(const BufferDesc& desc, const std::string& label) {
  for (Entry& entry : entries_) {
    if (entry.inUse || entry.desc != desc) continue;
    entry.inUse = true;
    entry.lastUsedFrame = frame_;
    gpu::labelObject(GL_BUFFER, entry.buffer->id(), label);
    return entry.buffer.get();
  }
  entries_.push_back(
      {desc, std::make_unique<gpu::Buffer>(label, desc.sizeBytes, /*dynamic=*/true), frame_, true});
  return entries_.back().buffer.get();
}

}  // namespace fovea::graph
