#include "engine/graph/executor.hpp"

#include <cassert>

namespace fovea::graph {

Executor::Executor(const gpu::ContextInfo& context, std::optional<gpu::TimingMode> forced)
    : timer_(gpu::chooseTimingMode(context, forced)), maxTextureSize_(context.maxTextureSize) {}

void Executor::beginFrame() {
  pool_.beginFrame();
  bufferPool_.beginFrame();
  const std::uint64_t frame = pool_.frame();
  std::erase_if(framebuffers_, [&](const auto& entry) {
    return frame - entry.second.lastUsedFrame > static_cast<std::uint64_t>(pool_.retainFrames());
  });
}

const gpu::Framebuffer& Executor::framebuffer(const std::vector<const gpu::Texture2D*>& colors,
                                              const gpu::Texture2D* depth) {
  std::vector<std::uint64_t> key;
  std::string label = "fbo:";
  for (const auto* color : colors) {
    key.push_back(color->serial());
    label += " " + color->label();
  }
  key.push_back(depth ? depth->serial() : 0);  // 0 (no texture's serial) separates "no depth"
  if (depth) label += " depth " + depth->label();
  auto it = framebuffers_.find(key);
  if (it == framebuffers_.end()) {
    auto created = gpu::Framebuffer::create(label, colors, depth);
    // The graph only hands passes textures it sized itself; a mismatch is a pass bug.
    assert(created && "framebuffer over graph textures failed");
    it = framebuffers_.emplace(key, CachedFramebuffer{std::move(*created), 0}).first;
  }
  it->second.lastUsedFrame = pool_.frame();
  return it->second.framebuffer;
}

}  // namespace fovea::graph
