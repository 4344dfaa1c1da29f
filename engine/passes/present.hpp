#pragma once
// The present pass: the frame's last step in a window, copying the finished
// picture onto a target the graph imported, usually the window's default
// framebuffer:
//
//   gpu::Framebuffer window = gpu::Framebuffer::defaultFramebuffer(w, h);
//   addPresentPass(graph, display, graph.importFramebuffer("window", window));
//
// A blit of colour attachment 0, nearest-neighbour when the sizes differ. A
// write to an import is an output, so the pass is never culled.
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

// Returns the target's version that holds the picture.
graph::Texture addPresentPass(graph::RenderGraph& graph, graph::Texture picture,
                              graph::Texture target);

}  // namespace fovea::passes
