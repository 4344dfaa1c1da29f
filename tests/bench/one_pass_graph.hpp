#pragma once
// What the pass-cost programs (blur_cost, ao_cost) share: textures made on
// the heap and one-pass render graphs run on prepared textures.
#include <cstdio>
#include <functional>
#include <memory>

#include <glm/glm.hpp>

#include "engine/gpu/gl.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::bench {

inline std::unique_ptr<gpu::Texture2D> makeTexture(const char* name, glm::ivec2 size,
                                                   gpu::TextureFormat format) {
  auto t = gpu::Texture2D::create(name, {size.x, size.y, format});
  return t ? std::make_unique<gpu::Texture2D>(std::move(*t)) : nullptr;
}

// Runs `add`'s one-pass graph on the executor; its output is copied to `out`
// when given. Errors are printed.
inline bool runGraph(graph::Executor& executor, glm::ivec2 size,
                     const std::function<core::Result<graph::Texture>(graph::RenderGraph&)>& add,
                     gpu::Texture2D* out = nullptr) {
  graph::RenderGraph graph(size);
  auto result = add(graph);
  if (!result) {
    std::fprintf(stderr, "%s\n", result.error().message.c_str());
    return false;
  }
  graph.markOutput(*result);
  if (!graph.compile(executor.limits()) || !graph.execute(executor)) return false;
  if (out)
    glCopyImageSubData(graph.outputTexture(*result).id(), GL_TEXTURE_2D, 0, 0, 0, 0, out->id(),
                       GL_TEXTURE_2D, 0, 0, 0, 0, size.x, size.y, 1);
  return true;
}

}  // namespace fovea::bench
