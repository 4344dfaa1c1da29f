#include "engine/graph/executor.hpp"

#include <algorithm>
#include <cassert>

namespace fovea::graph {

Executor::Executor(const gpu::ContextInfo& context, std::optional<gpu::TimingMode> forced)
    : timer_(gpu::chooseTimingMode(context, forced)), maxTextureSize_(context.maxTextureSize) {}

void Executor::beginFrame() {
  const std::vector<GLuint> freed = pool_.beginFrame();
  if (freed.empty()) return;
  std::erase_if(framebuffers_, [&](const auto& entry) {
    return std::any_of(entry.first.begin(), entry.first.end(), [&](GLuint name) {
      return std::find(freed.begin(), freed.end(), name) != freed.end();
    });
  });
}

const gpu::Framebuffer& Executor::framebuffer(const std::vector<const gpu::Texture2D*>& colors,
                                              const gpu::Texture2D* depth) {
  std::vector<GLuint> key;
  std::string label = "fbo:";
  for (const auto* color : colors) {
    key.push_back(color->id());
    label += " " + color->label();
  }
  key.push_back(depth ? depth->id() : 0);  // 0 separates "no depth" from a colour list
  if (depth) label += " depth " + depth->label();
  auto it = framebuffers_.find(key);
  if (it != framebuffers_.end()) return it->second;
  auto created = gpu::Framebuffer::create(label, colors, depth);
  // The graph only hands passes textures it sized itself; a mismatch is a pass bug.
  assert(created && "framebuffer over graph textures failed");
  return framebuffers_.emplace(key, std::move(*created)).first->second;
}

}  // namespace fovea::graph
