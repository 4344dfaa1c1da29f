#pragma once
// What outlives a frame's RenderGraph: the texture pool, framebuffers over
// pooled textures, the pass timer (GPU timer queries finish frames later) and
// the one fullscreen triangle every fullscreen pass draws.
#include <map>
#include <optional>
#include <vector>

#include "engine/gpu/context.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/fullscreen_triangle.hpp"
#include "engine/gpu/timer.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/graph/texture_pool.hpp"

namespace fovea::graph {

class Executor {
 public:
  explicit Executor(const gpu::ContextInfo& context, std::optional<gpu::TimingMode> forced = {});

  TexturePool& pool() { return pool_; }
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
  gpu::PassTimer timer_;
  int maxTextureSize_;
  gpu::FullscreenTriangle triangle_;
  // Keyed by attachment names; entries over freed textures are dropped
  // because GL reuses texture names.
  std::map<std::vector<GLuint>, gpu::Framebuffer> framebuffers_;
};

}  // namespace fovea::graph
