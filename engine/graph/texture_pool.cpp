#include "engine/graph/texture_pool.hpp"

namespace fovea::graph {

void TexturePool::beginFrame() {
  ++frame_;
  std::erase_if(entries_, [&](Entry& entry) {
    entry.inUse = false;
    return frame_ - entry.lastUsedFrame > static_cast<std::uint64_t>(retainFrames_);
  });
}

core::Result<gpu::Texture2D*> TexturePool::acquire(const ResolvedTextureDesc& desc,
                                                   const std::string& label) {
  for (Entry& entry : entries_) {
    if (entry.inUse || entry.desc != desc) continue;
    entry.inUse = true;
    entry.lastUsedFrame = frame_;
    entry.texture->relabel(label);
    return entry.texture.get();
  }
  auto texture = gpu::Texture2D::create(label, {desc.width, desc.height, desc.format, 1});
  if (!texture) return std::unexpected(texture.error());
  entries_.push_back({desc, std::make_unique<gpu::Texture2D>(std::move(*texture)), frame_, true});
  return entries_.back().texture.get();
}

}  // namespace fovea::graph
