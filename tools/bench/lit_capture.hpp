#pragma once
// The lit frame of one view in the two parts AO acts on, for the JND metric
// (reference/displayed_luminance.hpp): the JND judges the displayed image, so
// each method's AO is applied on the CPU to the same ambient and direct light
// the lighting pass would have given it. Read back from the GPU's own
// deferred frame with AO off, so the lights, materials and specular are the
// bench's frames' own.
#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/reference/displayed_luminance.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/gbuffer_capture.hpp"

namespace fovea::tools {

// Two frames with `settings`' lighting and composite (its AO is ignored):
// the scene's lights as they are, then with ambient 0; the ambient part is
// their difference. Top row first. A current GL context is required.
core::Result<reference::LitParts> captureLitParts(LoadedScene& loaded, const ViewSetup& setup,
                                                  const passes::DeferredFrameSettings& settings,
                                                  gpu::ShaderLibrary& shaders,
                                                  render::GpuSceneCache& gpuScene,
                                                  graph::Executor& executor);

}  // namespace fovea::tools
