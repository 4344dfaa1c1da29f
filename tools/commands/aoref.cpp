// `fovea aoref --scene S --out ref.exr [--camera N] [--res WxH] [--rays R]
//  [--radius M] [--seed N] [--threads N] [--build-dir DIR]`:
// ray-traced ground-truth AO (engine/reference/ao_raytrace.hpp) for the
// pixels of the scene's G-buffer, written as a one-channel EXR (top row
// first, 1 = unoccluded). The radius defaults to the SSAO pass's, so the two
// measure the same thing. Ctrl-C stops without writing.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/ssao.hpp"
#include "engine/scene/scene_file.hpp"
#include "tools/bench/gbuffer_capture.hpp"
#include "tools/bench/progress.hpp"
#include "tools/bench/scene_options.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;

struct Options {
  std::string scene, out;
  glm::ivec2 res{1280, 720};
  reference::AoRaytraceSettings settings;
  std::optional<int> threads;
  CameraChoice camera;
  std::filesystem::path buildDir;
};

core::Result<void> aoref(Options& o) {
  reference::AoRaytraceSettings& settings = o.settings;
  settings.threads = o.threads.value_or(0);
  const auto buildDir = std::filesystem::absolute(o.buildDir);
  const glm::ivec2 size = o.res;

  LoadedScene loaded;
  if (auto ok = scene::loadScene(o.scene, buildDir, loaded); !ok) return ok;
  auto camera = chooseCamera(o.camera, loaded);
  if (!camera) return std::unexpected(camera.error());

  auto context = gpu::createHeadlessContext({});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();  // a GL error fails the run (tools/main.cpp)
  const ViewSetup setup = makeViewSetup(*camera, size);
  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  auto gbuffer = captureGBuffer(loaded, setup, shaders, executor);
  if (!gbuffer) return std::unexpected(gbuffer.error());
  const auto start = std::chrono::steady_clock::now();
  auto rayScene = viewSpaceRayScene(loaded, setup.view);
  if (!rayScene) return std::unexpected(rayScene.error());
  const double buildS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  installInterruptHandler();
  ProgressBar bar("aoref", static_cast<double>(gbuffer->depth.size()));
  auto ao = reference::raytraceAo(*rayScene, gbuffer->view(), setup.projection, settings,
                                  [&](std::size_t done, std::size_t) {
                                    bar.update(static_cast<double>(done));
                                    return !interrupted();
                                  });
  bar.finish();
  if (!ao) return std::unexpected(ao.error());
  const double totalS =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  image::ImageFloat picture{size.x, size.y, 1, flipRows(toFloats(*ao), size.x, size.y)};
  if (auto written = image::writeImage(o.out, picture); !written) return written;
  double mean = 0.0;
  for (double v : *ao) mean += v;
  mean /= static_cast<double>(ao->size());
  const double rayCount = static_cast<double>(ao->size()) * settings.raysPerPixel;
  std::printf("scene: %s (%s), %zu triangles; %dx%d, %d rays per pixel, radius %.3g m, seed %llu\n",
              loaded.name.c_str(), camera->what.c_str(), rayScene->triangleCount(), size.x, size.y,
              settings.raysPerPixel, settings.radiusM,
              static_cast<unsigned long long>(settings.seed));
  std::printf("time: %.2f s (BVH %.2f s), %.1f M rays/s; mean AO %.4f\n", totalS, buildS,
              rayCount / (totalS - buildS) * 1e-6, mean);
  std::printf("wrote %s (%dx%d)\n", o.out.c_str(), size.x, size.y);
  return {};
}

cli::Run declareAoref(CLI::App& app) {
  auto o = std::make_shared<Options>();
  o->settings.radiusM = passes::SsaoSettings{}.radiusM;  // see the top of the file
  app.add_option("--scene", o->scene, "a scene description or a bare glTF file")
      ->required()
      ->type_name("S.json|S.gltf|S.glb");
  app.add_option("--out", o->out, "the one-channel EXR to write (1 = unoccluded)")
      ->required()
      ->type_name("ref.exr");
  cli::addSize(app, "--res", o->res, "the G-buffer's size in pixels");
  cli::addWholeNumber(app, "--rays", o->settings.raysPerPixel, 1, 1 << 20, "rays per pixel", "R");
  cli::addPositiveNumber(app, "--radius", o->settings.radiusM, 1e6,
                         "the occlusion radius in metres", "M");
  cli::addWholeNumber(app, "--seed", o->settings.seed, 1, 1 << 20, "the rays' random seed");
  cli::addWholeNumber(app, "--threads", o->threads, 1, 1 << 20,
                      "threads tracing rays (default: every core)");
  addCameraOptions(app, o->camera);
  addBuildDirOption(app, o->buildDir);
  return [o](const std::string&) {
    if (auto done = aoref(*o); !done) return cli::reportError("aoref", done.error());
    return 0;
  };
}

const cli::Registration registration{"aoref", "ray-traced ground-truth AO (Embree) as an EXR",
                                     declareAoref};

}  // namespace
