#include "engine/passes/present.hpp"

#include "engine/gpu/framebuffer.hpp"

namespace fovea::passes {

graph::Texture addPresentPass(graph::RenderGraph& graph, graph::Texture picture,
                              graph::Texture target) {
  struct Data {
    graph::Texture picture, target;
  };
  return graph
      .addPass<Data>(
          "present", graph::PassKind::present,
          [&](graph::PassBuilder& b, Data& d) {
            d.picture = b.read(picture);
            d.target = b.write(target);
          },
          [](const Data& d, graph::PassResources& r) {
            r.framebuffer({d.picture}).blitColorTo(r.framebuffer({d.target}));
          })
      .target;
}

}  // namespace fovea::passes
