#pragma once
// The walkthrough's debug views (V) over the frame's graph: the ROI mask,
// the sample heat map, the rate tiles and the history weight. Each view
// shows what the frame actually did, whatever the AO mode and the gaze:
// where the frame ran uniform AO (full mode, or the gaze-dependent modes'
// full-quality fallback while the gaze is lost or not there yet) the ROI is
// the whole frame and the heat map is Nmax everywhere; where it ran no rate
// tiles every tile is at rate 1; where nothing accumulates the history
// weight is 0; with AO off the view shows the frame. A view that shows
// something other than its own data says so in a label drawn into the
// picture. Never an error for a state the player can reach.
#include <string>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "game/frame_renderer.hpp"

namespace fovea::game {

struct ShownView {
  graph::Texture image;  // RGBA8 at the output size
  std::string note;      // what the label says; empty when the view shows its own data
};

// `frame`: what addDeferredFrame made of `settings` this frame.
core::Result<ShownView> addWalkViewPasses(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                          WalkView view, const passes::DeferredFrameOutputs& frame,
                                          const passes::DeferredFrameSettings& settings);

}  // namespace fovea::game
