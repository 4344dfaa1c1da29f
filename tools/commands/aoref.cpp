// `fovea aoref --scene S --out ref.exr [--camera N] [--res WxH] [--rays R]
//  [--radius M] [--seed N] [--threads N] [--build-dir DIR]`:
// ray-traced ground-truth AO (engine/reference/ao_raytrace.hpp) for the
// pixels of the scene's G-buffer, written as a one-channel EXR (top row
// first, 1 = unoccluded). The radius defaults to the SSAO pass's, so the two
// measure the same thing. Ctrl-C stops without writing.
#include <chrono>
#include <cstdio>

#include "engine/gpu/headless_context.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/ssao.hpp"
#include "engine/scene/scene_file.hpp"
#include "tools/bench/gbuffer_capture.hpp"
#include "tools/bench/progress.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;

core::Result<void> aoref(const cli::Args& args) {
  const auto sceneArg = args.value("scene");
  const auto outArg = args.value("out");
  if (!sceneArg) return core::fail("--scene FILE is required (.json, .gltf or .glb)");
  if (!outArg) return core::fail("--out FILE.exr is required");
  auto res = cli::parseSize(args.valueOr("res", "1280x720"), "--res");
  if (!res) return std::unexpected(res.error());
  reference::AoRaytraceSettings settings;
  settings.radiusM = passes::SsaoSettings{}.radiusM;
  if (auto text = args.value("radius")) {
    auto r = parsePositive(*text, "--radius", 1e6);
    if (!r) return std::unexpected(r.error());
    settings.radiusM = *r;
  }
  auto rays = wholeNumberOption(args, "rays", 256);
  auto seed = wholeNumberOption(args, "seed", 1);
  auto threads = wholeNumberOption(args, "threads", 1);
  if (!rays) return std::unexpected(rays.error());
  if (!seed) return std::unexpected(seed.error());
  if (!threads) return std::unexpected(threads.error());
  settings.raysPerPixel = *rays;
  settings.seed = static_cast<std::uint64_t>(*seed);
  settings.threads = args.value("threads") ? *threads : 0;
  const auto buildDir =
      std::filesystem::absolute(args.valueOr("build-dir", defaultBuildDir().string()));

  LoadedScene loaded;
  if (auto ok = scene::loadScene(*sceneArg, buildDir, loaded); !ok) return ok;
  auto camera = chooseCamera(args, loaded);
  if (!camera) return std::unexpected(camera.error());
  if (auto used = args.checkAllUsed(); !used) return used;

  auto context = gpu::createHeadlessContext({});
  if (!context) return std::unexpected(context.error());
  const ViewSetup setup = makeViewSetup(*camera, {res->first, res->second});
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

  image::ImageFloat picture{res->first, res->second, 1,
                            flipRows(toFloats(*ao), res->first, res->second)};
  if (auto written = image::writeImage(*outArg, picture); !written) return written;
  double mean = 0.0;
  for (double v : *ao) mean += v;
  mean /= static_cast<double>(ao->size());
  const double rayCount = static_cast<double>(ao->size()) * settings.raysPerPixel;
  std::printf("scene: %s (%s), %zu triangles; %dx%d, %d rays per pixel, radius %.3g m, seed %llu\n",
              loaded.name.c_str(), camera->what.c_str(), rayScene->triangleCount(), res->first,
              res->second, settings.raysPerPixel, settings.radiusM,
              static_cast<unsigned long long>(settings.seed));
  std::printf("time: %.2f s (BVH %.2f s), %.1f M rays/s; mean AO %.4f\n", totalS, buildS,
              rayCount / (totalS - buildS) * 1e-6, mean);
  std::printf("wrote %s (%dx%d)\n", outArg->c_str(), res->first, res->second);
  return {};
}

int runAoref(const cli::Args& args) {
  if (auto done = aoref(args); !done) return cli::reportError("aoref", done.error());
  return 0;
}

const cli::Registration registration{
    "aoref",
    "ray-traced ground-truth AO (Embree): --scene S --out ref.exr [--camera N] [--res WxH] "
    "[--rays R] [--radius M] [--seed N] [--threads N]",
    runAoref};

}  // namespace
