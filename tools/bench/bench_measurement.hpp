#pragma once
// The frame loop of one view: every variant's frames rendered interleaved
// (warm-up first, the order rotated each frame), each frame's passes timed
// by its variant's executor (warm-up frames never enter the times; GPU query
// results still in flight at the end are waited for) and the whole frame by
// the process's CPU clock;
// the last frame's AO and sample budget are read back into the variant.
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/program.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "tools/bench/bench_options.hpp"
#include "tools/bench/bench_variants.hpp"
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/gbuffer_capture.hpp"

namespace fovea::tools::bench {

// Borrows the run's options and shaders and the current scene's GPU meshes
// and textures (tools/bench/bench_run.hpp owns them).
class Measurement {
 public:
  Measurement(const Options& o, gpu::ShaderLibrary& shaders, render::GpuSceneCache& gpuScene)
      : o_(o), shaders_(shaders), gpuScene_(gpuScene) {}

  // o.warmup + o.frames frames of every variant; false: interrupted.
  core::Result<bool> renderVariants(LoadedScene& loaded, const ViewSetup& setup,
                                    std::vector<Variant>& variants);

 private:
  core::Result<void> renderFrame(const ViewSetup& setup, const render::FrameLists& lists,
                                 Variant& v, bool readBack, bool record);
  // Moves the variant's finished frames after the warm-up into its times.
  void recordTimings(Variant& v) const;

  const Options& o_;
  gpu::ShaderLibrary& shaders_;
  render::GpuSceneCache& gpuScene_;
};

}  // namespace fovea::tools::bench
