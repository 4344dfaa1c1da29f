#pragma once
// One `fovea bench` run (docs/bench.md): for each scene, camera and
// resolution, the G-buffer and the references (ray-traced AO, converged
// 512-sample SSAO), then every variant's frames (bench_measurement) and
// their rows (bench_report); with --timing-only, the frames alone and their
// times (bench_timing). The result files are rewritten after each view,
// so an interrupted run keeps the finished rows.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/context.hpp"
#include "engine/gpu/program.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "tools/bench/bench_measurement.hpp"
#include "tools/bench/bench_options.hpp"
#include "tools/bench/bench_report.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/bench_timing.hpp"
#include "tools/bench/camera_choice.hpp"

namespace fovea::tools::bench {

class Bench {
 public:
  Bench(Options options, gpu::Context& context) : o_(std::move(options)), context_(context) {}
  // measurement_ and report_ refer to the members above them.
  Bench(const Bench&) = delete;
  Bench& operator=(const Bench&) = delete;

  core::Result<bool> run();  // false: interrupted

  const std::vector<BenchRow>& rows() const { return rows_; }
  const std::vector<TimingRow>& timingRows() const { return timingRows_; }
  BenchMeta& meta() { return meta_; }

 private:
  // A view's frame settings (full-32 AO, the scene's specular, its display at
  // this render size) and the gazes GD-SSAO looks at.
  struct ViewFrame {
    passes::DeferredFrameSettings base;
    std::vector<BenchGaze> gazes;
  };
  core::Result<ViewFrame> viewFrame(const LoadedScene& loaded, glm::ivec2 size) const;
  core::Result<std::vector<std::size_t>> cameraIndices(const LoadedScene& loaded) const;
  core::Result<bool> runScene(LoadedScene& loaded);
  core::Result<bool> runView(LoadedScene& loaded, std::size_t cameraIndex, glm::ivec2 size);
  core::Result<bool> runTimingView(LoadedScene& loaded, std::size_t cameraIndex, glm::ivec2 size);

  Options o_;
  gpu::Context& context_;
  gpu::ShaderLibrary shaders_;
  render::GpuSceneCache gpuScene_;
  std::vector<BenchRow> rows_;
  std::vector<TimingRow> timingRows_;
  BenchMeta meta_;
  Measurement measurement_{o_, shaders_, gpuScene_};
  Report report_{o_, meta_, rows_};
};

}  // namespace fovea::tools::bench
