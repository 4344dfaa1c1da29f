// `fovea render --scene S --out F.png [--res WxH] [--camera N] [--ao off|full|gaze]
//  [--gaze X,Y] [--display paper|W_CM,H_CM,D_CM] [--scale S] [--nmin N] [--nmax N]
//  [--view final|ao|ao-raw|normals|depth|albedo|roi|samples] [--show-gaze]
//  [--samples N] [--ao-all-terms]
//  [--exposure E] [--eye X,Y,Z --look-at X,Y,Z] [--fov DEG] [--frames N]
//  [--build-dir DIR] [--graph F.dot]`:
// renders one frame of a scene headless through the render graph (G-buffer,
// SSAO + blur, lighting, composite), writes it, and prints the graph and the
// per-pass times with their timing mode. --scene takes a scene description
// (.json) or a bare .gltf/.glb (then a default light and, without --eye, a
// camera framing the scene's bounds).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/core/file.hpp"
#include "engine/ecs/world.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/readback.hpp"
#include "engine/gpu/shader_source.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/transform.hpp"
#include "tools/bench/scene_setup.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;
namespace fs = std::filesystem;

core::Result<void> render(const cli::Args& args) {
  const auto sceneArg = args.value("scene");
  const auto outArg = args.value("out");
  if (!sceneArg) return core::fail("--scene FILE is required (.json, .gltf or .glb)");
  if (!outArg) return core::fail("--out FILE.png is required");
  auto res = cli::parseSize(args.valueOr("res", "1280x720"), "--res");
  if (!res) return std::unexpected(res.error());
  // --width W --height H, as issue 4 spells it, override --res.
  const auto width = args.value("width"), height = args.value("height");
  if (width.has_value() != height.has_value())
    return core::fail("--width and --height go together");
  if (width) {
    res = cli::parseSize(*width + "x" + *height, "--width/--height");
    if (!res) return std::unexpected(res.error());
  }

  passes::DeferredFrameSettings settings;
  const std::string aoText = args.valueOr("ao", "full");
  const auto aoMode = passes::parseAoMode(aoText);
  if (!aoMode) return core::fail("--ao: expected off, full or gaze, found \"", aoText, "\"");
  settings.ao.mode = *aoMode;
  // roi and samples show the foveation model; the rest are composite views.
  const std::string viewText = args.valueOr("view", "final");
  const bool foveationView = viewText == "roi" || viewText == "samples";
  if (!foveationView) {
    const auto view = passes::parseCompositeView(viewText);
    if (!view)
      return core::fail(
          "--view: expected final, ao, ao-raw, normals, depth, albedo, roi or "
          "samples, found \"",
          viewText, "\"");
    settings.composite.view = *view;
  } else if (settings.ao.mode != passes::AoMode::gaze) {
    return core::fail("--view ", viewText, " shows the gaze-dependent budget: it needs --ao gaze");
  }
  auto wholeNumber = [](const std::string& text, const std::string& option) -> core::Result<int> {
    auto n = parsePositive(text, option, 64);
    if (!n || *n != std::floor(*n))
      return core::fail(option, ": expected a whole number from 1 to 64, found \"", text, "\"");
    return static_cast<int>(*n);
  };
  foveation::FoveationSettings& foveation = settings.ao.foveation;
  if (auto samples = args.value("samples")) {  // full-frame SSAO with N samples
    auto n = wholeNumber(*samples, "--samples");
    if (!n) return std::unexpected(n.error());
    foveation.maxSamples = *n;
    foveation.minSamples = std::min(foveation.minSamples, *n);
  }
  if (auto text = args.value("nmax")) {
    auto n = wholeNumber(*text, "--nmax");
    if (!n) return std::unexpected(n.error());
    foveation.maxSamples = *n;
  }
  if (auto text = args.value("nmin")) {
    auto n = wholeNumber(*text, "--nmin");
    if (!n) return std::unexpected(n.error());
    foveation.minSamples = *n;
  }
  if (auto text = args.value("scale")) {
    auto scale = parsePositive(*text, "--scale", 1e6);
    if (!scale) return std::unexpected(scale.error());
    foveation.scale = *scale;
  }
  if (auto valid = foveation.validate("--nmin/--nmax/--scale"); !valid) return valid;
  const bool showGaze = args.flag("show-gaze");
  if (auto exposure = args.value("exposure")) {
    auto e = parsePositive(*exposure, "--exposure", 1e6);
    if (!e) return std::unexpected(e.error());
    settings.composite.exposure = static_cast<float>(*e);
  }
  settings.lighting.aoOnAllTerms = args.flag("ao-all-terms");
  int frames = 1;
  if (auto text = args.value("frames")) {
    auto n = parsePositive(*text, "--frames", 1000);
    if (!n) return std::unexpected(n.error());
    frames = static_cast<int>(*n);
  }
  const fs::path buildDir = fs::absolute(args.valueOr("build-dir", defaultBuildDir().string()));
  const auto graphFile = args.value("graph");

  LoadedScene loaded;
  if (auto ok = scene::loadScene(*sceneArg, buildDir, loaded); !ok) return ok;
  const glm::ivec2 renderSize(res->first, res->second);
  // Display geometry and gaze: the options, else the scene's defaults.
  const auto& sceneDisplay = loaded.display;
  auto displayGeometry = foveation::DisplayGeometry::make(
      sceneDisplay.widthCm, sceneDisplay.heightCm, sceneDisplay.distanceCm,
      sceneDisplay.resolutionPx, renderSize, "the scene's display");
  if (auto text = args.value("display"))
    displayGeometry = foveation::DisplayGeometry::parse(*text, renderSize);
  if (!displayGeometry) return std::unexpected(displayGeometry.error());
  settings.display = displayGeometry->withRenderSize(renderSize);
  settings.gaze.valid = true;  // a fixed point: no tracker, no widening
  settings.gaze.positionPx = loaded.defaultGazePx
                                 ? glm::dvec2(*loaded.defaultGazePx) * glm::dvec2(renderSize) /
                                       glm::dvec2(sceneDisplay.resolutionPx)
                                 : settings.display.centrePx();
  if (auto text = args.value("gaze")) {
    auto gaze = cli::parsePoint(*text, "--gaze", "in render pixels (origin top-left)");
    if (!gaze) return std::unexpected(gaze.error());
    settings.gaze.positionPx = *gaze;
  }
  auto camera = chooseCamera(args, loaded);
  if (!camera) return std::unexpected(camera.error());
  if (auto used = args.checkAllUsed(); !used) return used;
  settings.lighting.specular = loaded.specular;

  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());

  const float aspect = static_cast<float>(res->first) / static_cast<float>(res->second);
  const glm::mat4 viewMatrix = glm::inverse(camera->world);
  const glm::mat4 projection =
      scene::reversedZInfinitePerspective(camera->verticalFovRad, aspect, camera->nearM);
  render::GpuSceneCache gpuScene;
  auto lists = render::collectFrameLists(loaded.world, loaded.assets, gpuScene, viewMatrix,
                                         projection, loaded.textured);
  if (!lists) return std::unexpected(lists.error());
  render::SceneLights& lights = lists->lights;
  if (loaded.bareGltf && lights.directional.empty() && lights.points.empty()) {
    // A bare model brings no light: one from above the viewer's shoulder.
    lights.directional.push_back(
        {glm::normalize(glm::mat3(viewMatrix) * glm::vec3(-0.3f, -1.0f, -0.5f)), glm::vec3(2.0f)});
  }

  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  std::unique_ptr<graph::RenderGraph> frame;
  passes::DeferredFrameOutputs outputs;
  for (int i = 0; i < frames; ++i) {
    frame = std::make_unique<graph::RenderGraph>(glm::ivec2(res->first, res->second));
    auto added = passes::addDeferredFrame(*frame, shaders, {lists->draws, viewMatrix, projection},
                                          lights, settings);
    if (!added) return std::unexpected(added.error());
    outputs = *added;
    graph::Texture shown = outputs.display;
    if (viewText == "roi") {
      auto mask = passes::addRoiMaskPass(*frame, shaders, outputs.budget);
      if (!mask) return std::unexpected(mask.error());
      shown = *mask;
    } else if (viewText == "samples") {
      auto heat = passes::addSampleHeatMapPass(*frame, shaders, outputs.samples,
                                               foveation.minSamples, foveation.maxSamples);
      if (!heat) return std::unexpected(heat.error());
      shown = *heat;
    }
    if (showGaze) {
      auto overlaid = passes::addGazeOverlayPass(*frame, shaders, shown, settings.gaze.positionPx);
      if (!overlaid) return std::unexpected(overlaid.error());
      shown = *overlaid;
    }
    outputs.display = shown;
    frame->markOutput(outputs.display);
    if (auto compiled = frame->compile(executor.limits()); !compiled) return compiled;
    if (auto executed = frame->execute(executor); !executed) return executed;
  }

  const gpu::Texture2D& display = frame->outputTexture(outputs.display);
  const image::Image8 picture{display.width(), display.height(), 4,
                              gpu::readRgba8(display, gpu::RowOrder::topFirst)};
  if (auto written = image::writeImage(*outArg, picture); !written) return written;

  std::printf("scene: %s (%s); %zu draws, %zu culled; %zu point and %zu directional lights\n",
              loaded.name.c_str(), camera->what.c_str(), outputs.gbuffer.drawCount,
              outputs.gbuffer.culledCount, lights.points.size(), lights.directional.size());
  std::printf("ao: %s, view: %s\n", passes::aoModeName(outputs.effectiveAo), viewText.c_str());
  if (outputs.effectiveAo == passes::AoMode::gaze) {
    const double mean = foveation::meanSampleCount(outputs.budget, renderSize.x, renderSize.y);
    std::printf(
        "gaze (%.1f, %.1f) px on %s; f_d %.2f cpd, s %.2f, N %d..%d; mean %.2f samples "
        "per pixel (%.1f%% of full %d)\n",
        settings.gaze.positionPx.x, settings.gaze.positionPx.y,
        foveation::describe(settings.display).c_str(), outputs.budget.displayLimitCpd,
        outputs.budget.scale, foveation.minSamples, foveation.maxSamples, mean,
        100.0 * mean / foveation.maxSamples, foveation.maxSamples);
  }
  std::printf("%s", frame->dump().c_str());
  for (const auto& variant : shaders.compiledVariants())
    std::printf("compiled: %s\n", variant.c_str());
  const gpu::FrameTimings& timings = executor.timings();
  if (timings.passes.empty()) {
    std::printf("timing mode: %s (no frame finished yet: try --frames 4)\n",
                gpu::timingModeName(timings.mode));
  } else {
    for (const auto& pass : timings.passes)
      std::printf("pass %-14s %9.2f ms\n", pass.name.c_str(), pass.milliseconds);
    std::printf("total %-13s %9.2f ms (frame %llu, timing mode: %s)\n", "", timings.totalMs(),
                static_cast<unsigned long long>(timings.frame), gpu::timingModeName(timings.mode));
  }
  if (graphFile) {
    if (auto written = core::writeFileAtomic(*graphFile, frame->dumpGraphviz()); !written)
      return written;
    std::printf("graph: %s\n", graphFile->c_str());
  }
  std::printf("wrote %s (%dx%d)\n", outArg->c_str(), picture.width, picture.height);
  return {};
}

int runRender(const cli::Args& args) {
  if (auto done = render(args); !done) return cli::reportError("render", done.error());
  return 0;
}

const cli::Registration registration{
    "render",
    "render a scene headless: --scene S.json|S.glb --out F.png [--res WxH] [--camera N] "
    "[--ao off|full|gaze] [--gaze X,Y] [--display paper|W,H,D] [--scale S] [--nmin N] [--nmax N] "
    "[--view final|ao|ao-raw|normals|depth|albedo|roi|samples] [--show-gaze] [--samples N]",
    runRender,
    {"ao-all-terms", "show-gaze"}};

}  // namespace
