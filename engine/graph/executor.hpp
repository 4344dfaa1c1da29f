#pragma once
// What outlives a frame's RenderGraph: the texture and buffer pools, framebuffers over
// pooled textures, the pass timer (GPU timer queries finish frames later) and
// the one fullscreen triangle every fullscreen pass draws.
#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "engine/gpu/context.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/fullscreen_triangle.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/graph/buffer_pool.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/graph/texture_pool.hpp"

namespace fovea::graph {

class Executor {
 public:
  explicit Executor(const gpu::ContextInfo& context, std::optional<gpu::TimingMode> forced = {});

  TexturePool& pool() { return pool_; }
  BufferPool& bufferPool() { return bufferPool_; }
  gpu::PassTimer& timer() { return timer_; }
  // Per-pass milliseconds of the latest finished frame, with the timing mode.
  const gpu::FrameTimings& timings() const { return timer_.latest(); }
  GraphLimits limits() const { return {maxTextureSize_}; }

  // Called by RenderGraph::execute at the start of a frame.
  void beginFrame();
  const gpu::Framebuffer& framebuffer(const std::vector<const gpu::Texture2D*>& colors,
                                      const gpu::Texture2D* depth);
  std::size_t framebufferCount() const { return framebuffers_.size(); }
  const gpu::FullscreenTriangle& fullscreenTriangle() const { return triangle_; }

 private:
  TexturePool pool_;
  BufferPool bufferPool_;
  gpu::PassTimer timer_;
  int maxTextureSize_;
  gpu::FullscreenTriangle triangle_;
  // Keyed by the attachments' serials, not their GL names: a host's new
  // texture may get a deleted one's name, and a framebuffer still holds the
  // deleted texture's storage. An entry unused for as long as the pool keeps
  // an unused texture is dropped, which frees that storage too.
  struct CachedFramebuffer {
    gpu::Framebuffer framebuffer;
    std::uint64_t lastUsedFrame = 0;
  };
  std::map<std::vector<std::uint64_t>, CachedFramebuffer> framebuffers_;
};

}  // namespace fovea::graph
