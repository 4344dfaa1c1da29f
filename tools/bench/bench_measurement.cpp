#include "tools/bench/bench_measurement.hpp"

#include "engine/passes/gd_ssao.hpp"

#include <time.h>

#include "engine/gpu/readback.hpp"
#include "tools/bench/progress.hpp"

namespace fovea::tools::bench {
namespace {

double processCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

}  // namespace

core::Result<bool> Measurement::renderVariants(LoadedScene& loaded, const ViewSetup& setup,
                                               std::vector<Variant>& variants) {
  // The view does not move: its draw and light lists serve every frame.
  auto lists = render::collectFrameLists(loaded.world, loaded.assets, gpuScene_, setup.view,
                                         setup.projection, loaded.textured);
  if (!lists) return std::unexpected(lists.error());
  const int total = o_.warmup + o_.frames;
  ProgressBar bar("  frames", static_cast<double>(total * variants.size()));
  for (int f = 0; f < total; ++f)
    for (std::size_t k = 0; k < variants.size(); ++k) {
      if (interrupted()) {
        bar.finish();
        return false;
      }
      // Rotate the order each frame so no variant always runs first.
      Variant& v = variants[(k + static_cast<std::size_t>(f)) % variants.size()];
      if (v.path) v.settings.gaze = (*v.path)[static_cast<std::size_t>(f)];
      auto ran = renderFrame(setup, *lists, v, f == total - 1 && !o_.timingOnly, f >= o_.warmup);
      if (!ran) return std::unexpected(ran.error());
      bar.update(static_cast<double>(f * variants.size() + k + 1));
    }
  bar.finish();
  // GPU queries: the last frames' results are still in flight.
  for (Variant& v : variants) {
    v.executor->timer().finish();
    recordTimings(v);
  }
  return true;
}

void Measurement::recordTimings(Variant& v) const {
  // Each variant's executor runs only its frames: 1..warmup are the warm-up.
  for (auto& t : v.executor->timer().takeFinished()) {
    if (t.frame <= static_cast<std::uint64_t>(o_.warmup) || t.passes.empty()) continue;
    // On rate grids (half, multirate) the estimator and the blur run once per rate.
    v.estimatorMs.push_back(passes::aoEstimatorMs(t).value_or(0.0));
    v.blurMs.push_back(passes::aoBlurMs(t).value_or(0.0));
    v.aoChainMs.push_back(passes::aoChainMs(t).value_or(0.0));
    v.frameMs.push_back(t.totalMs());
    v.timed.push_back(std::move(t));
  }
}

core::Result<void> Measurement::renderFrame(const ViewSetup& setup, const render::FrameLists& lists,
                                            Variant& v, bool readBack, bool record) {
  graph::RenderGraph frame(setup.size);
  auto outputs = passes::addDeferredFrame(
      frame, shaders_, {lists.draws, setup.view, setup.projection}, lists.lights, v.settings);
  if (!outputs) return std::unexpected(outputs.error());
  frame.markOutput(outputs->display);
  if (readBack) {
    frame.markOutput(outputs->ao);
    // On rate grids (half, multirate) there is no raw AO at the render size.
    if (outputs->aoRaw.valid()) frame.markOutput(outputs->aoRaw);
  }
  if (auto ok = frame.compile(v.executor->limits()); !ok) return ok;
  // On llvmpipe the process's CPU time measures the frame's work however
  // busy the shared machine is, where wall time does not.
  const double cpuBefore = processCpuMs();
  if (auto ok = frame.execute(*v.executor); !ok) return ok;
  const double cpuMs = processCpuMs() - cpuBefore;
  if (record) v.frameCpuMs.push_back(cpuMs);
  recordTimings(v);
  if (readBack) {
    v.ao = frame.outputTexture(outputs->ao).readFloats(gpu::RowOrder::topFirst);
    if (outputs->aoRaw.valid())
      v.aoRaw = frame.outputTexture(outputs->aoRaw).readFloats(gpu::RowOrder::topFirst);
  }
  v.budget = outputs->budget;
  return {};
}

}  // namespace fovea::tools::bench
