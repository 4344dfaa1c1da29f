#include "tools/bench/bench_measurement.hpp"

#include <time.h>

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
  const passes::SceneLights lights = passes::collectSceneLights(loaded.world, setup.view);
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
      auto ran = renderFrame(loaded, setup, lights, v, f == total - 1, f >= o_.warmup);
      if (!ran) return std::unexpected(ran.error());
      bar.update(static_cast<double>(f * variants.size() + k + 1));
    }
  bar.finish();
  return true;
}

core::Result<void> Measurement::renderFrame(LoadedScene& loaded, const ViewSetup& setup,
                                            const passes::SceneLights& lights, Variant& v,
                                            bool readBack, bool record) {
  graph::RenderGraph frame(setup.size);
  passes::GBufferInputs inputs{loaded.world, loaded.assets, meshes_,
                               textures_,    setup.view,    setup.projection};
  auto outputs = passes::addDeferredFrame(frame, shaders_, inputs, lights, v.settings);
  if (!outputs) return std::unexpected(outputs.error());
  frame.markOutput(outputs->display);
  if (readBack) {
    frame.markOutput(outputs->ao);
    frame.markOutput(outputs->aoRaw);
  }
  if (auto ok = frame.compile(v.executor->limits()); !ok) return ok;
  // On llvmpipe the process's CPU time measures the frame's work however
  // busy the shared machine is, where wall time does not.
  const double cpuBefore = processCpuMs();
  if (auto ok = frame.execute(*v.executor); !ok) return ok;
  const double cpuMs = processCpuMs() - cpuBefore;
  if (record) v.frameCpuMs.push_back(cpuMs);
  const gpu::FrameTimings& t = v.executor->timings();
  if (record && !t.passes.empty() && t.frame != v.lastFrame) {
    v.lastFrame = t.frame;
    v.ssaoMs.push_back(t.passMs("ssao").value_or(0.0));
    v.blurMs.push_back(t.passMs("ao blur").value_or(0.0));
    v.frameMs.push_back(t.totalMs());
  }
  if (readBack) {
    v.ao = flipRows(frame.outputTexture(outputs->ao).readFloats(), setup.size.x, setup.size.y);
    v.aoRaw =
        flipRows(frame.outputTexture(outputs->aoRaw).readFloats(), setup.size.x, setup.size.y);
    v.budget = outputs->budget;
  }
  return {};
}

}  // namespace fovea::tools::bench
