#pragma once
// One frame of the walkthrough through the render graph: the deferred frame
// with GD-SSAO from a camera pose, plus the foveation debug views and the
// gaze cursor. Shared by the window and the headless tour so both draw the
// same picture. The GPU meshes, textures and shader programs live here and
// outlive each frame's graph.
#include <memory>
#include <string>

#include "engine/anim/camera_pose.hpp"
#include "engine/core/result.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/render_graph.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "game/walk_scene.hpp"

namespace fovea::game {

// What the frame shows: the composite's views plus the foveation model's
// (rate: the multi-rate AO's rate per tile; history: the temporal
// accumulation's weight).
enum class WalkView { final, ao, roi, samples, rate, history };
const char* walkViewName(WalkView view);

struct FrameView {
  anim::CameraPose pose;
  float verticalFovRad = 1.0471976f;
  float nearM = 0.05f;
  glm::ivec2 size{1280, 720};
  WalkView view = WalkView::final;
  bool showGaze = false;
};

struct RenderedFrame {
  const gpu::Texture2D* display = nullptr;  // RGBA8, bottom row first (GL)
  passes::DeferredFrameOutputs outputs;
  // What the debug view's label says when it shows something other than its
  // own data (walk_views.hpp); empty otherwise.
  std::string viewNote;
};

class FrameRenderer {
 public:
  // Builds, compiles and executes the frame's graph on `executor`; with a
  // `window`, the graph's present pass also puts the picture on it.
  core::Result<RenderedFrame> render(scene::LoadedScene& scene, const FrameView& view,
                                     passes::DeferredFrameSettings settings,
                                     graph::Executor& executor,
                                     const gpu::Framebuffer* window = nullptr);
  // Uploads every mesh (and, in a textured scene, every base-colour
  // texture) of `scene` now; frames otherwise upload each on the first frame
  // that draws it. The soak run calls it first, so no upload falls after
  // its baseline however far the cameras have yet to go.
  core::Result<void> uploadScene(const scene::LoadedScene& scene);

 private:
  // The AO's history for temporal accumulation, where the caller's settings
  // bring none (one view, one history).
  passes::AoHistory aoHistory_;
  render::GpuSceneCache gpuScene_;
  gpu::ShaderLibrary shaders_;
  std::unique_ptr<graph::RenderGraph> graph_;  // kept until the next frame: owns the display
};

// Mean AO estimator samples per render pixel of a frame: N(E) averaged in gaze mode, Nmax
// (over rate²) in full mode, the tiles' N(E)/rate² in multirate mode, 0 off.
double meanSamplesPerPixel(const RenderedFrame& frame, const passes::GdSsaoSettings& ao,
                           glm::ivec2 size);

}  // namespace fovea::game
