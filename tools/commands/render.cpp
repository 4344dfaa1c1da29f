// `fovea render --scene S --out F.png [--res WxH] [--camera N] [--ao off|full|gaze|multirate]
//  [--ao-rate 1|2|4] [--ao-temporal [--ao-history-samples N] [--ao-frame-divisor D]]
//  [--ao-estimator hemisphere|gtao] [--ao-radius M] [--ao-intensity K]
//  [--gaze X,Y] [--display paper|W_CM,H_CM,D_CM] [--scale S] [--nmin N] [--nmax N]
//  [--view final|ao|ao-raw|normals|depth|albedo|roi|samples|rate|history] [--show-gaze]
//  [--samples N] [--ao-all-terms]
//  [--exposure E] [--eye X,Y,Z --look-at X,Y,Z] [--fov DEG] [--warmup N] [--frames N]
//  [--build-dir DIR] [--graph F.dot]`:
// renders a scene headless through the render graph (G-buffer, SSAO + blur,
// lighting, composite): --warmup frames (shader compilation happens on the
// first draw, so the first frame's times are not the pass's), then --frames
// timed ones; writes the last, and prints the graph and the per-pass times
// (one frame's, or the median of the timed frames'), each naming its frames
// and the timing mode. --scene takes a scene description
// (.json) or a bare .gltf/.glb (then a default light and, without --eye, a
// camera framing the scene's bounds).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/ao/ao_choice.hpp"
#include "engine/core/file.hpp"
#include "engine/core/median.hpp"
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
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/scene_options.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;
namespace fs = std::filesystem;

struct Options {
  std::string scene, out;
  glm::ivec2 res{1280, 720};
  std::optional<int> width, height;  // --width W --height H, as issue 4 spells it, override --res
  std::string ao = "full";
  ao::AoChoice aoChoice;  // --ao-estimator, --ao-radius, --ao-intensity: over the scene's
  std::string view = "final";
  std::optional<int> samples, nmax, nmin;
  std::string aoRate = "1";  // the finest rate any tile computes at (GdSsaoSettings::rate)
  bool aoTemporal = false;   // temporal accumulation over the rendered frames
  std::optional<int> aoHistorySamples, aoFrameDivisor;
  std::optional<double> scale, exposure;
  bool showGaze = false, aoAllTerms = false;
  int warmup = 2, frames = 1;
  std::optional<std::string> display;
  std::optional<glm::dvec2> gaze;
  CameraChoice camera;
  fs::path buildDir;
  std::optional<std::string> graphFile;
};

// --ao-estimator, --ao-radius and --ao-intensity, each value checked as a
// scene file's "ao" is (engine/ao/ao_choice.hpp).
void addAoChoiceOptions(CLI::App& app, ao::AoChoice& choice) {
  const passes::GdSsaoSettings defaults;
  cli::addRead(
      app, "--ao-estimator", choice.estimator,
      [](std::string_view text) { return ao::readAoEstimator(text); },
      "what estimates the AO: the paper's hemisphere SSAO or the horizon-based GTAO (default: "
      "the scene's, else " +
          std::string(ao::aoEstimatorName(ao::defaultAoEstimator)) + ")",
      ao::aoEstimatorNames("|", "|"));
  cli::addRead(
      app, "--ao-radius", choice.radiusM,
      [](std::string_view text) { return ao::readAoRadiusM(text); },
      "the AO radius in metres (default: the scene's, else " + cli::defaultText(defaults.radiusM) +
          ")",
      "M");
  cli::addRead(
      app, "--ao-intensity", choice.intensity,
      [](std::string_view text) { return ao::readAoIntensity(text); },
      "the exponent on AO where lighting applies it: 1 as estimated, 2 darker, 0 none (default: "
      "the scene's, else " +
          cli::defaultText(defaults.intensity) + ")",
      "K");
}

core::Result<void> render(const Options& o) {
  if (o.width.has_value() != o.height.has_value())
    return core::fail("--width and --height go together");
  const glm::ivec2 renderSize = o.width ? glm::ivec2(*o.width, *o.height) : o.res;

  passes::DeferredFrameSettings settings;
  settings.ao.mode = passes::parseAoMode(o.ao).value();
  settings.ao.rate = std::stoi(o.aoRate);  // one of the choices
  if ((o.aoHistorySamples || o.aoFrameDivisor) && !o.aoTemporal)
    return core::fail(
        "--ao-history-samples and --ao-frame-divisor set the temporal "
        "accumulation: they need --ao-temporal");
  settings.ao.temporal.enabled = o.aoTemporal;
  if (o.aoHistorySamples) settings.ao.temporal.historySamples = *o.aoHistorySamples;
  if (o.aoFrameDivisor) settings.ao.temporal.frameSampleDivisor = *o.aoFrameDivisor;
  // The camera stands still over the frames: they accumulate (warm-up too).
  passes::AoHistory history;
  settings.aoHistory = &history;
  // roi, samples and rate show the foveation model; the rest are composite views.
  const std::string& viewText = o.view;
  const bool rateView = viewText == "rate";
  const bool historyView = viewText == "history";
  if (historyView && !o.aoTemporal)
    return core::fail(
        "--view history shows the temporal accumulation's weight: it needs "
        "--ao-temporal");
  const bool foveationView = viewText == "roi" || viewText == "samples" || rateView;
  const bool onRateGrids = settings.ao.mode == passes::AoMode::multirate || settings.ao.rate != 1;
  if (historyView) {
    settings.composite.view = passes::CompositeView::ao;  // reads no material
  } else if (!foveationView) {
    settings.composite.view = passes::parseCompositeView(viewText).value();
    if (settings.composite.view == passes::CompositeView::aoRaw && onRateGrids)
      return core::fail("--view ao-raw: with --ao ", o.ao, " at rate ", o.aoRate,
                        " the raw AO exists only on the rate grids; use --view ao");
  } else if (rateView && !onRateGrids) {
    return core::fail(
        "--view rate shows the AO's rate tiles: it needs --ao multirate or "
        "--ao-rate 2|4");
  } else if (!rateView && !passes::isGazeDependent(settings.ao.mode)) {
    return core::fail("--view ", viewText,
                      " shows the gaze-dependent budget: it needs --ao gaze or multirate");
  } else {
    // The composite is not shown: a view that reads no material, so the
    // G-buffer writes no albedo or specular.
    settings.composite.view = passes::CompositeView::ao;
  }
  foveation::FoveationSettings& foveation = settings.ao.foveation;
  if (o.samples) {  // full-frame SSAO with N samples
    foveation.maxSamples = *o.samples;
    foveation.minSamples = std::min(foveation.minSamples, *o.samples);
  }
  if (o.nmax) foveation.maxSamples = *o.nmax;
  if (o.nmin) foveation.minSamples = *o.nmin;
  if (o.scale) foveation.scale = *o.scale;
  if (auto valid = foveation.validate("--nmin/--nmax/--scale"); !valid) return valid;
  const bool showGaze = o.showGaze;
  settings.lighting.aoOnAllTerms = o.aoAllTerms;
  const int warmup = o.warmup;
  const int frames = o.warmup + o.frames;
  const fs::path buildDir = fs::absolute(o.buildDir);
  const auto& graphFile = o.graphFile;

  LoadedScene loaded;
  if (auto ok = scene::loadScene(o.scene, buildDir, loaded); !ok) return ok;
  // The AO's estimator, radius and intensity: the options, else the scene's.
  passes::applyAoChoice(settings.ao, loaded.ao);
  passes::applyAoChoice(settings.ao, o.aoChoice);
  // The scene's look (exposure, ambient, sky) over the defaults.
  if (loaded.look.exposure) settings.composite.exposure = loaded.look.exposure;
  if (loaded.look.autoExposureKey)
    settings.composite.autoExposure.key = *loaded.look.autoExposureKey;
  if (loaded.look.ambient) settings.lighting.ambient = *loaded.look.ambient;
  if (loaded.look.skyColor) settings.lighting.skyColor = *loaded.look.skyColor;
  if (o.exposure) settings.composite.exposure = static_cast<float>(*o.exposure);
  // Display geometry and gaze: the options, else the scene's defaults.
  const auto& sceneDisplay = loaded.display;
  auto displayGeometry = foveation::DisplayGeometry::make(
      sceneDisplay.widthCm, sceneDisplay.heightCm, sceneDisplay.distanceCm,
      sceneDisplay.resolutionPx, renderSize, "the scene's display");
  if (o.display) displayGeometry = foveation::DisplayGeometry::parse(*o.display, renderSize);
  if (!displayGeometry) return std::unexpected(displayGeometry.error());
  settings.display = displayGeometry->withRenderSize(renderSize);
  settings.gaze.valid = true;  // a fixed point: no tracker, no widening
  settings.gaze.positionPx = loaded.defaultGazePx
                                 ? glm::dvec2(*loaded.defaultGazePx) * glm::dvec2(renderSize) /
                                       glm::dvec2(sceneDisplay.resolutionPx)
                                 : settings.display.centrePx();
  if (o.gaze) settings.gaze.positionPx = *o.gaze;
  auto camera = chooseCamera(o.camera, loaded);
  if (!camera) return std::unexpected(camera.error());
  settings.lighting.specular = loaded.specular;

  auto context = gpu::createHeadlessContext({.debugContext = true});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());

  const float aspect = static_cast<float>(renderSize.x) / static_cast<float>(renderSize.y);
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
  // The executor numbers its frames from 1: frames 1..warmup are not timed.
  std::vector<gpu::FrameTimings> timed;
  const auto keepTimed = [&] {
    for (auto& t : executor.timer().takeFinished())
      if (t.frame > static_cast<std::uint64_t>(warmup)) timed.push_back(std::move(t));
  };
  for (int i = 0; i < frames; ++i) {
    frame = std::make_unique<graph::RenderGraph>(renderSize);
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
    } else if (rateView) {
      // A lost gaze would make full mode at rate 1, which has no tiles.
      if (!outputs.rateTiles.valid())
        return core::fail("--view rate: the frame's AO ran as ",
                          passes::aoModeName(outputs.effectiveAo), " at the render resolution");
      auto rates =
          passes::addAoRateTileViewPass(*frame, shaders, outputs.rateTiles, outputs.rateTileSizePx);
      if (!rates) return std::unexpected(rates.error());
      shown = *rates;
    } else if (historyView) {
      // min(1, accumulated samples / cap), as the AO view shows AO.
      auto weight = passes::addGrayViewPass(*frame, shaders, outputs.aoHistoryWeight);
      if (!weight) return std::unexpected(weight.error());
      shown = *weight;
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
    keepTimed();
  }
  executor.timer().finish();  // GPU queries: the last frames' results
  keepTimed();

  const gpu::Texture2D& display = frame->outputTexture(outputs.display);
  const image::Image8 picture{display.width(), display.height(), 4,
                              gpu::readRgba8(display, gpu::RowOrder::topFirst)};
  if (auto written = image::writeImage(o.out, picture); !written) return written;

  std::printf("scene: %s (%s); %zu draws, %zu culled; %zu point and %zu directional lights\n",
              loaded.name.c_str(), camera->what.c_str(), outputs.gbuffer.drawCount,
              outputs.gbuffer.culledCount, lights.points.size(), lights.directional.size());
  std::printf("ao: %s, view: %s\n", passes::aoModeName(outputs.effectiveAo), viewText.c_str());
  if (outputs.effectiveAo != passes::AoMode::off)
    std::printf("ao estimator: %s, radius %g m, intensity %g\n",
                passes::aoEstimatorName(settings.ao.estimator), settings.ao.radiusM,
                settings.ao.intensity);
  if (settings.ao.temporal.enabled)
    std::printf("ao temporal: %d frames accumulated, cap %d samples, frame divisor %d\n",
                static_cast<int>(history.frameIndex()), outputs.aoTemporalCap,
                settings.ao.temporal.frameSampleDivisor);
  if (outputs.rateTiles.valid())
    std::printf("ao on rate grids: %d px tiles%s\n", outputs.rateTileSizePx,
                outputs.effectiveAo != passes::AoMode::multirate
                    ? (", every tile at 1/" + std::to_string(settings.ao.rate)).c_str()
                : settings.ao.rate != 1 ? (", each at the rate the eye needs there, 1/" +
                                           std::to_string(settings.ao.rate) + " at the finest")
                                              .c_str()
                                        : ", each at the rate the eye needs there");
  if (passes::isGazeDependent(outputs.effectiveAo)) {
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
  std::printf("timing mode: %s; %d warm-up frame(s) rendered and not timed\n",
              gpu::timingModeName(executor.timer().mode()), warmup);
  if (timed.empty()) {
    std::printf("no frame timed\n");
  } else {
    std::vector<std::uint64_t> numbers;
    std::vector<double> totals;
    for (const auto& t : timed) {
      numbers.push_back(t.frame);
      totals.push_back(t.totalMs());
    }
    const std::string which = gpu::describeTimedFrames(numbers, static_cast<std::uint64_t>(warmup));
    for (const auto& pass : gpu::medianTimings(timed).passes)
      std::printf("pass %-14s %9.2f ms  %s\n", pass.name.c_str(), pass.milliseconds, which.c_str());
    std::printf("total %-13s %9.2f ms  %s\n", "", core::median(totals), which.c_str());
  }
  if (graphFile) {
    if (auto written = core::writeFileAtomic(*graphFile, frame->dumpGraphviz()); !written)
      return written;
    std::printf("graph: %s\n", graphFile->c_str());
  }
  std::printf("wrote %s (%dx%d)\n", o.out.c_str(), picture.width, picture.height);
  return {};
}

cli::Run declareRender(CLI::App& app) {
  auto o = std::make_shared<Options>();
  app.add_option("--scene", o->scene, "a scene description or a bare glTF file")
      ->required()
      ->type_name("S.json|S.gltf|S.glb");
  app.add_option("--out", o->out, "the image to write")->required()->type_name("F.png");
  cli::addSize(app, "--res", o->res, "the render size in pixels");
  cli::addWholeNumber(app, "--width", o->width, 1, 1 << 20, "with --height: the render size", "W");
  cli::addWholeNumber(app, "--height", o->height, 1, 1 << 20, "with --width: the render size", "H");
  cli::addChoice(app, "--ao", o->ao, {"off", "full", "gaze", "multirate"},
                 "ambient occlusion: none, full-frame SSAO, GD-SSAO, or GD-SSAO on rate tiles "
                 "(full, half or quarter resolution as the eye needs)");
  cli::addChoice(app, "--ao-rate", o->aoRate, {"1", "2", "4"},
                 "compute the AO at 1/1, 1/2 or 1/4 of the resolution, upsampled (with --ao "
                 "multirate: the finest rate a tile takes)");
  app.add_flag("--ao-temporal", o->aoTemporal,
               "accumulate the AO over the frames rendered (the camera stands still)");
  cli::addWholeNumber(app, "--ao-history-samples", o->aoHistorySamples, 0, 64,
                      "with --ao-temporal: the cap on the accumulated samples (0: 4 x Nmax with "
                      "--ao gaze or multirate, else Nmax)")
      ->default_str("0");
  cli::addWholeNumber(app, "--ao-frame-divisor", o->aoFrameDivisor, 1, 64,
                      "with --ao-temporal: where history makes up the rest, a frame takes "
                      "1/D of the samples (either estimator, at any rate)")
      ->default_str("1");
  addAoChoiceOptions(app, o->aoChoice);
  cli::addRead(
      app, "--gaze", o->gaze,
      [](std::string_view text) {
        return cli::parsePoint(text, "in render pixels (origin top-left)");
      },
      "the gaze in render pixels, origin top-left (default: the scene's, else the centre)", "X,Y");
  app.add_option("--display", o->display,
                 "the display: paper, or its size and distance in cm (default: the scene's)")
      ->type_name("paper|W,H,D");
  // Optional, so that --samples and --nmax/--nmin combine as documented; their
  // defaults are the settings'.
  const passes::DeferredFrameSettings defaults;
  const foveation::FoveationSettings& foveation = defaults.ao.foveation;
  cli::addPositiveNumber(app, "--scale", o->scale, 1e6, "s, the fovea's widening (>= 1)", "S")
      ->default_str(cli::defaultText(foveation.scale));
  cli::addWholeNumber(app, "--nmin", o->nmin, 1, 64, "GD-SSAO's fewest samples per pixel")
      ->default_str(cli::defaultText(foveation.minSamples));
  cli::addWholeNumber(app, "--nmax", o->nmax, 1, 64, "GD-SSAO's most samples per pixel")
      ->default_str(cli::defaultText(foveation.maxSamples));
  cli::addChoice(
      app, "--view", o->view,
      {"final", "ao", "ao-raw", "normals", "depth", "albedo", "roi", "samples", "rate", "history"},
      "what to write; roi and samples show the sample budget (with --ao gaze or "
      "multirate), rate the AO's rate per tile (on rate grids), history the "
      "temporal accumulation's weight (with --ao-temporal)");
  app.add_flag("--show-gaze", o->showGaze, "mark the gaze on the image");
  cli::addWholeNumber(app, "--samples", o->samples, 1, 64, "full-frame SSAO with N samples");
  app.add_flag("--ao-all-terms", o->aoAllTerms, "AO darkens direct light too, not only ambient");
  cli::addPositiveNumber(app, "--exposure", o->exposure, 1e6,
                         "a fixed exposure (default: the scene's, else automatic, the "
                         "log-average luminance)",
                         "E")
      ->default_str("auto");
  cli::addWholeNumber(app, "--warmup", o->warmup, 0, 1000,
                      "frames rendered first and not timed (shaders compile on the first)");
  cli::addWholeNumber(app, "--frames", o->frames, 1, 1000,
                      "frames timed after the warm-up; with more than one, the median");
  app.add_option("--graph", o->graphFile, "also write the render graph as Graphviz")
      ->type_name("F.dot");
  addCameraOptions(app, o->camera);
  addBuildDirOption(app, o->buildDir);
  return [o](const std::string&) {
    if (auto done = render(*o); !done) return cli::reportError("render", done.error());
    return 0;
  };
}

const cli::Registration registration{"render", "render a scene headless", declareRender};

}  // namespace
