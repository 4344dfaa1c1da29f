#include "tools/bench/bench_run.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "engine/core/clock.hpp"
#include "engine/core/parallel.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/reference/converged_ssao.hpp"
#include "engine/reference/heightfield_ao.hpp"
#include "engine/scene/scene_file.hpp"
#include "tools/bench/bench_images.hpp"
#include "tools/bench/bench_jnd.hpp"
#include "tools/bench/gbuffer_capture.hpp"
#include "tools/bench/lit_capture.hpp"
#include "tools/bench/progress.hpp"

namespace fovea::tools::bench {
namespace {

constexpr int kConvergedSamples = 512;

}  // namespace

core::Result<bool> Bench::run() {  // false: interrupted
  std::error_code error;
  const fs::path folder = o_.timingOnly ? o_.out : o_.out / "images";
  fs::create_directories(folder, error);
  if (error) return core::fail("--out: cannot create ", folder.string());
  meta_.context = gpu::describe(context_.info());
  meta_.timingMode = gpu::timingModeName(gpu::chooseTimingMode(context_.info()));
  meta_.frames = o_.frames;
  meta_.warmup = o_.warmup;
  meta_.rays = o_.rays;
  meta_.command = o_.command;
  for (const auto& file : o_.scenes) {
    LoadedScene loaded;
    if (auto ok = scene::loadScene(file, o_.buildDir, loaded); !ok) {
      std::printf("skipping %s: %s\n", file.string().c_str(), ok.error().message.c_str());
      continue;
    }
    // The previous scene's GPU meshes and textures are not needed again.
    gpuScene_ = render::GpuSceneCache{};
    auto done = runScene(loaded);
    if (!done) return done;
    if (!*done) return false;
  }
  return true;
}

core::Result<std::vector<std::size_t>> Bench::cameraIndices(const LoadedScene& loaded) const {
  std::vector<std::size_t> indices = o_.cameras;
  if (indices.empty()) {
    for (std::size_t i = 0; i < loaded.cameras.size(); ++i) indices.push_back(i);
  } else {
    for (std::size_t c : indices)
      if (c >= loaded.cameras.size())
        return core::fail("--cameras: ", loaded.name, " has ", loaded.cameras.size(),
                          " cameras, no camera ", c);
  }
  if (indices.empty()) return core::fail(loaded.name, ": the scene has no camera");
  return indices;
}

core::Result<bool> Bench::runScene(LoadedScene& loaded) {
  auto cameras = cameraIndices(loaded);
  if (!cameras) return std::unexpected(cameras.error());
  for (std::size_t camera : *cameras)
    for (glm::ivec2 size : o_.resolutions) {
      auto done = runView(loaded, camera, size);
      if (!done || !*done) return done;
    }
  return true;
}

// References and full-frame SSAO depend on the view only: made once for all
// gazes; GD-SSAO for every gaze is rendered interleaved with them.
core::Result<Bench::ViewFrame> Bench::viewFrame(const LoadedScene& loaded, glm::ivec2 size) const {
  ViewFrame frame;
  frame.base.ao.mode = passes::AoMode::full;
  // The scene's AO radius and intensity (its estimator is each method's own);
  // the references take the same radius.
  passes::applyAoChoice(frame.base.ao, loaded.ao);
  frame.base.lighting.specular = loaded.specular;
  // The scene's look (exposure, ambient, sky) over the defaults.
  if (loaded.look.exposure) frame.base.composite.exposure = loaded.look.exposure;
  if (loaded.look.autoExposureKey)
    frame.base.composite.autoExposure.key = *loaded.look.autoExposureKey;
  if (loaded.look.ambient) frame.base.lighting.ambient = *loaded.look.ambient;
  if (loaded.look.skyColor) frame.base.lighting.skyColor = *loaded.look.skyColor;
  auto display = foveation::DisplayGeometry::make(
      loaded.display.widthCm, loaded.display.heightCm, loaded.display.distanceCm,
      loaded.display.resolutionPx, size, "the scene's display");
  if (!display) return std::unexpected(display.error());
  frame.base.display = display->withRenderSize(size);
  frame.gazes = placeGazes(o_.gazes, frame.base.display, o_.warmup + o_.frames);
  return frame;
}

core::Result<bool> Bench::runView(LoadedScene& loaded, std::size_t cameraIndex, glm::ivec2 size) {
  if (o_.timingOnly) return runTimingView(loaded, cameraIndex, size);
  const ChosenCamera camera = sceneCamera(loaded, cameraIndex);
  const ViewSetup setup = makeViewSetup(camera, size);
  const std::string tag = loaded.name + "_cam" + std::to_string(cameraIndex) + "_" +
                          std::to_string(size.x) + "x" + std::to_string(size.y);
  core::Stopwatch phase;
  // G-buffer, ray tracing, 512-sample SSAO, frames, metrics, JND (its lit
  // frame included), height-field AO
  std::array<double, 7> seconds{};
  graph::Executor captureExecutor(context_.info());
  auto gbuffer = captureGBuffer(loaded, setup, shaders_, captureExecutor);
  if (!gbuffer) return std::unexpected(gbuffer.error());
  seconds[0] = phase.elapsedSec();

  auto frame = viewFrame(loaded, size);
  if (!frame) return std::unexpected(frame.error());
  const passes::DeferredFrameSettings& base = frame->base;
  const std::vector<BenchGaze>& gazes = frame->gazes;
  std::printf(
      "%s: references (%d rays per pixel, traced and through the depth buffer; %d-sample "
      "SSAO)\n",
      tag.c_str(), o_.rays, kConvergedSamples);
  phase.restart();
  auto rayScene = viewSpaceRayScene(loaded, setup.view);
  if (!rayScene) return std::unexpected(rayScene.error());
  reference::AoRaytraceSettings raySettings;
  raySettings.radiusM = base.ao.radiusM;
  raySettings.raysPerPixel = o_.rays;
  ProgressBar rayBar("  ray-traced AO", static_cast<double>(gbuffer->depth.size()));
  auto traced = reference::raytraceAo(*rayScene, gbuffer->view(), setup.projection, raySettings,
                                      [&](std::size_t done, std::size_t) {
                                        rayBar.update(static_cast<double>(done));
                                        return !interrupted();
                                      });
  rayBar.finish();
  if (!traced) return interrupted() ? core::Result<bool>(false) : std::unexpected(traced.error());
  seconds[1] = phase.elapsedSec();
  // The screen-space ground truth: the same rays and radius, marched through
  // the depth buffer, each pixel occluding one radius deep behind its surface
  // (docs/ssao.md "Where SSAO's error comes from": solid to infinity it is
  // darker than ray tracing by 0.04-0.07, one radius deep unbiased). A
  // failure is the run's: the reference is not optional.
  phase.restart();
  reference::HeightfieldAoSettings heightSettings(raySettings);
  heightSettings.thicknessM = raySettings.radiusM;
  ProgressBar heightBar("  height-field AO", static_cast<double>(gbuffer->depth.size()));
  auto heightfield = reference::heightfieldAo(gbuffer->view(), setup.projection, heightSettings,
                                              [&](std::size_t done, std::size_t) {
                                                heightBar.update(static_cast<double>(done));
                                                return !interrupted();
                                              });
  heightBar.finish();
  if (!heightfield) {
    if (interrupted()) return false;
    return core::fail("the screen-space ground truth (reference::heightfieldAo): ",
                      heightfield.error().message);
  }
  seconds[6] = phase.elapsedSec();
  phase.restart();
  auto converged = reference::convergedSsao(
      gbuffer->view(), setup.projection,
      {.radiusM = base.ao.radiusM,
       .biasM = base.ao.ssao.biasM,
       .biasDepthFactor = base.ao.ssao.biasDepthFactor,
       .sampleCount = kConvergedSamples,
       .perPixelSampleCount = {}},
      {.relativeDepthThreshold = base.ao.blurSettings.relativeDepthThreshold,
       .normalThresholdDeg = base.ao.blurSettings.normalThresholdDeg},
      core::hardwareThreads());
  if (!converged) return std::unexpected(converged.error());
  if (interrupted()) return false;
  seconds[2] = phase.elapsedSec();
  const std::vector<float> tracedTop = flipRows(toFloats(*traced), size.x, size.y);
  const std::vector<float> convergedTop = flipRows(toFloats(*converged), size.x, size.y);
  const std::vector<float> heightfieldTop = flipRows(toFloats(*heightfield), size.x, size.y);
  if (auto ok = writeGray(o_.out / "images" / (tag + "_raytraced.png"), tracedTop, size); !ok)
    return std::unexpected(ok.error());
  if (auto ok = writeGray(o_.out / "images" / (tag + "_ssao512.png"), convergedTop, size); !ok)
    return std::unexpected(ok.error());
  if (auto ok = writeGray(o_.out / "images" / (tag + "_heightfield.png"), heightfieldTop, size);
      !ok)
    return std::unexpected(ok.error());

  phase.restart();
  std::vector<Variant> variants = makeVariants(base, gazes, o_.estimators, context_.info());
  auto rendered = measurement_.renderVariants(loaded, setup, variants);
  if (!rendered || !*rendered) return rendered;
  seconds[3] = phase.elapsedSec();

  // The paper's reference: full-frame 32-sample hemisphere SSAO (a run with
  // references always has it, bench.cpp).
  const Variant& full32 = *findFull(variants, passes::AoEstimator::hemisphere, kReferenceSamples);
  const References refs{&full32.ao, &convergedTop, &tracedTop, &heightfieldTop};

  phase.restart();
  auto lit = captureLitParts(loaded, setup, base, shaders_, gpuScene_, captureExecutor);
  if (!lit) return std::unexpected(lit.error());
  measureJnd(variants, refs, *lit, base.display, gazes, o_.out / "images", tag);
  if (interrupted()) return false;
  seconds[5] = phase.elapsedSec();

  phase.restart();
  for (const auto& v : variants)
    if (v.gaze < 0 && (v.samples == kReferenceSamples || v.samples == 8))
      (void)writeGray(o_.out / "images" / (tag + "_" + v.label() + ".png"), v.ao, size);
  fullFrameErrors(variants, refs, size);
  for (std::size_t g = 0; g < gazes.size(); ++g)
    report_.appendRows(loaded.name, cameraIndex, size, tag, base.display, gazes[g],
                       static_cast<int>(g), variants, refs);
  seconds[4] = phase.elapsedSec();
  double total = 0.0;
  for (double s : seconds) total += s;
  std::printf(
      "  %s took %.1f s: G-buffer %.1f s, ray-traced AO %.1f s, height-field AO %.1f s, "
      "%d-sample SSAO %.1f s, %zu frames %.1f s, metrics %.1f s, JND %.1f s\n",
      tag.c_str(), total, seconds[0], seconds[1], seconds[6], kConvergedSamples, seconds[2],
      variants.size() * (o_.warmup + o_.frames), seconds[3], seconds[4], seconds[5]);
  if (auto ok = writeBenchResults(o_.out, rows_, meta_); !ok)
    std::fprintf(stderr, "fovea bench: %s\n", ok.error().message.c_str());
  return true;
}

// --timing-only: the same variants and frame loop, then only their times.
core::Result<bool> Bench::runTimingView(LoadedScene& loaded, std::size_t cameraIndex,
                                        glm::ivec2 size) {
  const ViewSetup setup = makeViewSetup(sceneCamera(loaded, cameraIndex), size);
  auto frame = viewFrame(loaded, size);
  if (!frame) return std::unexpected(frame.error());
  const passes::DeferredFrameSettings& base = frame->base;
  const std::vector<BenchGaze>& gazes = frame->gazes;
  std::vector<Variant> variants = makeVariants(base, gazes, o_.estimators, context_.info());
  auto rendered = measurement_.renderVariants(loaded, setup, variants);
  if (!rendered || !*rendered) return rendered;
  for (std::size_t g = 0; g < gazes.size(); ++g) {
    auto rows =
        bench::timingRows(loaded.name, cameraIndex, size, gazes[g], static_cast<int>(g), variants);
    std::printf("%s", timingTable(rows, o_.warmup, meta_.timingMode).c_str());
    for (auto& row : rows) timingRows_.push_back(std::move(row));
  }
  if (auto ok = writeTimingResults(o_.out, timingRows_, meta_); !ok)
    std::fprintf(stderr, "fovea bench: %s\n", ok.error().message.c_str());
  return true;
}

}  // namespace fovea::tools::bench
