// `fovea bench [--scene S|all] [--cameras all|0,1,..] [--res 1280x720,1920x1080]
//  [--gaze center,corners] [--frames N] [--warmup N] [--rays R] [--out DIR]
//  [--no-plots] [--build-dir DIR]`:
// error against run time (docs/bench.md). For each scene, camera, resolution
// and gaze it renders the deferred frame with full-frame SSAO at n = 2 … 64
// samples and GD-SSAO at s = 1, 1.5, 2, interleaved in one process, takes the
// median time of the AO pass, the blur and the frame over N frames after the
// warm-up, and measures each method's AO against full 32-sample SSAO (the
// paper's reference), converged 512-sample SSAO and ray-traced AO. Writes
// results.csv/json and report.md after every configuration (atomically), AO
// images, and plots through tools/plot_bench.py. Ctrl-C keeps finished rows.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/shader_source.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/composite_frame.hpp"
#include "engine/passes/gbuffer_textures.hpp"
#include "engine/scene/gpu_mesh.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/converged_ssao.hpp"
#include "tools/bench/gbuffer_capture.hpp"
#include "tools/bench/progress.hpp"
#include "tools/cli.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;
namespace fs = std::filesystem;

constexpr int kReferenceSamples = 32;  // the paper's full-frame reference
constexpr int kConvergedSamples = 512;
const std::vector<int> kFullSamples{2, 4, 8, 16, 24, 32, 48, 64};
const std::vector<double> kGazeScales{1.0, 1.5, 2.0};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) items.push_back(item);
  return items;
}

struct GazePoint {
  std::string name;
  glm::dvec2 px;
};

// center: the screen centre; corners: the four corners, 10% in from the edges.
core::Result<std::vector<GazePoint>> parseGazes(const std::string& text, glm::ivec2 size) {
  std::vector<GazePoint> gazes;
  const glm::dvec2 s(size);
  for (const auto& item : splitList(text)) {
    if (item == "center") {
      gazes.push_back({"center", s * 0.5});
    } else if (item == "corners") {
      gazes.push_back({"corner-tl", {0.1 * s.x, 0.1 * s.y}});
      gazes.push_back({"corner-tr", {0.9 * s.x, 0.1 * s.y}});
      gazes.push_back({"corner-bl", {0.1 * s.x, 0.9 * s.y}});
      gazes.push_back({"corner-br", {0.9 * s.x, 0.9 * s.y}});
    } else {
      return core::fail("--gaze: expected center or corners (comma-separated), found \"", item,
                        "\" (trace:F is not implemented yet)");
    }
  }
  if (gazes.empty()) return core::fail("--gaze: no gaze given");
  return gazes;
}

struct Variant {
  std::string method;
  int samples = 0;
  double scale = 0.0;
  passes::DeferredFrameSettings settings;
  // One executor per variant: with GPU queries, times arrive frames later,
  // and a shared executor would mix variants.
  std::unique_ptr<graph::Executor> executor;
  std::vector<double> ssaoMs, blurMs, frameMs;
  std::vector<double> frameCpuMs;  // process CPU time of the frame (llvmpipe's threads included)
  std::uint64_t lastFrame = 0;
  std::vector<float> ao;     // blurred, top row first
  std::vector<float> aoRaw;  // before the blur: bit-identical to full-32 in the white spot
  foveation::SampleBudget budget;
};

double processCpuMs() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

core::Result<void> writeGray(const fs::path& file, std::span<const float> values, glm::ivec2 size) {
  image::Image8 picture{size.x, size.y, 1, {}};
  picture.pixels.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    picture.pixels[i] =
        static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(values[i], 0.0f, 1.0f)));
  return image::writeImage(file, picture);
}

struct Options {
  std::vector<fs::path> scenes;
  std::string cameras = "all";
  std::vector<glm::ivec2> resolutions;
  std::string gaze = "center";
  int frames = 5, warmup = 1, rays = 256;
  fs::path out = "out/bench";
  fs::path buildDir;
  bool plots = true;
  std::string command;
};

core::Result<Options> parseOptions(const cli::Args& args) {
  Options o;
  const std::string scene = args.valueOr("scene", "all");
  if (scene == "all") {
    const fs::path dir = gpu::shaderRoot().parent_path() / "assets" / "scenes";
    o.scenes = {dir / "cathedral.json", dir / "dragon_box.json"};
  } else {
    for (const auto& s : splitList(scene)) o.scenes.emplace_back(s);
  }
  for (const auto& r : splitList(args.valueOr("res", "1280x720"))) {
    auto size = cli::parseSize(r, "--res");
    if (!size) return std::unexpected(size.error());
    o.resolutions.emplace_back(size->first, size->second);
  }
  o.cameras = args.valueOr("cameras", "all");
  o.gaze = args.valueOr("gaze", "center");
  if (auto gazes = parseGazes(o.gaze, {1, 1}); !gazes) return std::unexpected(gazes.error());
  auto frames = wholeNumberOption(args, "frames", o.frames);
  auto warmup = args.value("warmup") == std::optional<std::string>("0")
                    ? core::Result<int>(0)
                    : wholeNumberOption(args, "warmup", o.warmup);
  auto rays = wholeNumberOption(args, "rays", o.rays);
  if (!frames) return std::unexpected(frames.error());
  if (!warmup) return std::unexpected(warmup.error());
  if (!rays) return std::unexpected(rays.error());
  o.frames = *frames;
  o.warmup = *warmup;
  o.rays = *rays;
  o.out = args.valueOr("out", o.out.string());
  o.plots = !args.flag("no-plots");
  o.buildDir = fs::absolute(args.valueOr("build-dir", defaultBuildDir().string()));
  return o;
}

std::vector<Variant> makeVariants(const passes::DeferredFrameSettings& base,
                                  const gpu::ContextInfo& info) {
  std::vector<Variant> variants;
  for (int n : kFullSamples) {
    Variant v;
    v.method = "full";
    v.samples = n;
    v.settings = base;
    v.settings.ao.mode = passes::AoMode::full;
    v.settings.ao.foveation.maxSamples = n;
    v.settings.ao.foveation.minSamples = std::min(v.settings.ao.foveation.minSamples, n);
    variants.push_back(std::move(v));
  }
  for (double s : kGazeScales) {
    Variant v;
    v.method = "gaze";
    v.samples = kReferenceSamples;
    v.scale = s;
    v.settings = base;
    v.settings.ao.mode = passes::AoMode::gaze;
    v.settings.ao.foveation.maxSamples = kReferenceSamples;
    v.settings.ao.foveation.scale = s;
    variants.push_back(std::move(v));
  }
  for (auto& v : variants) v.executor = std::make_unique<graph::Executor>(info);
  return variants;
}

struct Totals {
  double done = 0.0, total = 1.0;
};

class Bench {
 public:
  Bench(Options options, gpu::Context& context) : o_(std::move(options)), context_(context) {}

  core::Result<bool> run() {  // false: interrupted
    std::error_code error;
    fs::create_directories(o_.out / "images", error);
    if (error) return core::fail("--out: cannot create ", (o_.out / "images").string());
    meta_.context = gpu::describe(context_.info());
    meta_.timingMode = gpu::timingModeName(gpu::chooseTimingMode(context_.info()));
    meta_.frames = o_.frames;
    meta_.warmup = o_.warmup;
    meta_.rays = o_.rays;
    meta_.command = o_.command;
    for (const auto& file : o_.scenes) {
      LoadedScene loaded;
      if (auto ok = loadScene(file, o_.buildDir, loaded); !ok) {
        std::printf("skipping %s: %s\n", file.string().c_str(), ok.error().message.c_str());
        continue;
      }
      auto done = runScene(loaded);
      if (!done) return done;
      if (!*done) return false;
    }
    return true;
  }

  const std::vector<BenchRow>& rows() const { return rows_; }
  BenchMeta& meta() { return meta_; }

 private:
  core::Result<std::vector<std::size_t>> cameraIndices(const LoadedScene& loaded) const {
    std::vector<std::size_t> indices;
    if (o_.cameras == "all") {
      for (std::size_t i = 0; i < loaded.cameras.size(); ++i) indices.push_back(i);
    } else {
      for (const auto& c : splitList(o_.cameras)) {
        const long n = std::strtol(c.c_str(), nullptr, 10);
        if (n < 0 || n >= static_cast<long>(loaded.cameras.size()))
          return core::fail("--cameras: ", loaded.name, " has ", loaded.cameras.size(),
                            " cameras, no camera ", c);
        indices.push_back(static_cast<std::size_t>(n));
      }
    }
    if (indices.empty()) return core::fail(loaded.name, ": the scene has no camera");
    return indices;
  }

  core::Result<bool> runScene(LoadedScene& loaded) {
    auto cameras = cameraIndices(loaded);
    if (!cameras) return std::unexpected(cameras.error());
    for (std::size_t camera : *cameras)
      for (glm::ivec2 size : o_.resolutions) {
        auto done = runView(loaded, camera, size);
        if (!done || !*done) return done;
      }
    return true;
  }

  // References depend on the view only: computed once for all gazes.
  core::Result<bool> runView(LoadedScene& loaded, std::size_t cameraIndex, glm::ivec2 size) {
    const ChosenCamera camera = sceneCamera(loaded, cameraIndex);
    const ViewSetup setup = makeViewSetup(camera, size);
    const std::string tag = loaded.name + "_cam" + std::to_string(cameraIndex) + "_" +
                            std::to_string(size.x) + "x" + std::to_string(size.y);
    graph::Executor captureExecutor(context_.info());
    auto gbuffer = captureGBuffer(loaded, setup, shaders_, captureExecutor);
    if (!gbuffer) return std::unexpected(gbuffer.error());

    passes::DeferredFrameSettings base;
    base.ao.mode = passes::AoMode::full;
    base.gbuffer.useTextures = loaded.textured;
    base.lighting.specular = loaded.specular;
    std::printf("%s: references (%d rays per pixel, %d-sample SSAO)\n", tag.c_str(), o_.rays,
                kConvergedSamples);
    auto rayScene = viewSpaceRayScene(loaded, setup.view);
    if (!rayScene) return std::unexpected(rayScene.error());
    reference::AoRaytraceSettings raySettings;
    raySettings.radiusM = base.ao.ssao.radiusM;
    raySettings.raysPerPixel = o_.rays;
    ProgressBar rayBar("  ray-traced AO", static_cast<double>(gbuffer->depth.size()));
    auto traced = reference::raytraceAo(*rayScene, gbuffer->view(), setup.projection, raySettings,
                                        [&](std::size_t done, std::size_t) {
                                          rayBar.update(static_cast<double>(done));
                                          return !interrupted();
                                        });
    rayBar.finish();
    if (!traced) return interrupted() ? core::Result<bool>(false) : std::unexpected(traced.error());
    auto converged = convergedSsao(gbuffer->view(), setup.projection, base.ao.ssao,
                                   base.ao.blurSettings, kConvergedSamples, 0 + threads());
    if (!converged) return std::unexpected(converged.error());
    if (interrupted()) return false;
    const std::vector<float> tracedTop = flipRows(toFloats(*traced), size.x, size.y);
    const std::vector<float> convergedTop = flipRows(toFloats(*converged), size.x, size.y);
    if (auto ok = writeGray(o_.out / "images" / (tag + "_raytraced.png"), tracedTop, size); !ok)
      return std::unexpected(ok.error());
    if (auto ok = writeGray(o_.out / "images" / (tag + "_ssao512.png"), convergedTop, size); !ok)
      return std::unexpected(ok.error());

    auto display = foveation::DisplayGeometry::make(
        loaded.display.widthCm, loaded.display.heightCm, loaded.display.distanceCm,
        loaded.display.resolutionPx, size, "the scene's display");
    if (!display) return std::unexpected(display.error());
    base.gaze.display = display->withRenderSize(size);
    auto gazes = parseGazes(o_.gaze, size);
    if (!gazes) return std::unexpected(gazes.error());
    for (const auto& gaze : *gazes) {
      auto done = runGaze(loaded, cameraIndex, setup, tag, base, gaze, tracedTop, convergedTop);
      if (!done || !*done) return done;
    }
    return true;
  }

  static int threads() {
    return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }

  core::Result<bool> runGaze(LoadedScene& loaded, std::size_t cameraIndex, const ViewSetup& setup,
                             const std::string& viewTag, passes::DeferredFrameSettings base,
                             const GazePoint& gaze, const std::vector<float>& traced,
                             const std::vector<float>& converged) {
    base.gaze.gazePx = gaze.px;
    auto variants = makeVariants(base, context_.info());
    const passes::SceneLights lights = passes::collectSceneLights(loaded.world, setup.view);
    const int total = o_.warmup + o_.frames;
    ProgressBar bar("  " + gaze.name + " frames", static_cast<double>(total * variants.size()));
    for (int f = 0; f < total; ++f)
      for (std::size_t k = 0; k < variants.size(); ++k) {
        if (interrupted()) {
          bar.finish();
          return false;
        }
        // Rotate the order each frame so no variant always runs first.
        Variant& v = variants[(k + static_cast<std::size_t>(f)) % variants.size()];
        auto ran = renderFrame(loaded, setup, lights, v, f == total - 1, f >= o_.warmup);
        if (!ran) return std::unexpected(ran.error());
        bar.update(static_cast<double>(f * variants.size() + k + 1));
      }
    bar.finish();
    appendRows(loaded, cameraIndex, setup, viewTag, base, gaze, variants, traced, converged);
    return true;
  }

  core::Result<void> renderFrame(LoadedScene& loaded, const ViewSetup& setup,
                                 const passes::SceneLights& lights, Variant& v, bool readBack,
                                 bool record) {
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

  void appendRows(LoadedScene& loaded, std::size_t cameraIndex, const ViewSetup& setup,
                  const std::string& viewTag, const passes::DeferredFrameSettings& base,
                  const GazePoint& gaze, std::vector<Variant>& variants,
                  const std::vector<float>& traced, const std::vector<float>& converged) {
    const glm::ivec2 size = setup.size;
    const std::string tag = viewTag + "_" + gaze.name;
    const Variant* full32 = nullptr;
    const Variant* paper = nullptr;
    for (const auto& v : variants) {
      if (v.method == "full" && v.samples == kReferenceSamples) full32 = &v;
      if (v.method == "gaze" && v.scale == 1.0) paper = &v;
    }
    auto whiteSpot = [&](const Variant& v) {
      const auto counts = foveation::sampleCountMap(v.budget, size.x, size.y);
      std::vector<float> mask(counts.size()), level(counts.size());
      for (std::size_t i = 0; i < counts.size(); ++i) {
        mask[i] = counts[i] >= v.budget.maxSamples ? 1.0f : 0.0f;
        level[i] = static_cast<float>(counts[i]) / static_cast<float>(v.budget.maxSamples);
      }
      return std::pair{mask, level};
    };
    const auto [paperMask, paperLevels] = whiteSpot(*paper);
    (void)writeGray(o_.out / "images" / (tag + "_roi.png"), paperLevels, size);
    const double fullAo = median(full32->ssaoMs) + median(full32->blurMs);
    const double fullFrame = median(full32->frameMs);
    const double fullCpu = median(full32->frameCpuMs);
    const std::array<const std::vector<float>*, 3> refs{&full32->ao, &converged, &traced};
    for (const auto& v : variants) {
      BenchRow row;
      row.scene = loaded.name;
      row.camera = static_cast<int>(cameraIndex);
      row.width = size.x;
      row.height = size.y;
      row.gaze = gaze.name;
      row.gazeX = gaze.px.x;
      row.gazeY = gaze.px.y;
      row.method = v.method;
      row.samples = v.samples;
      row.scale = v.scale;
      std::vector<float> mask = paperMask;
      if (v.method == "gaze") {
        const auto [ownMask, levels] = whiteSpot(v);
        mask = ownMask;
        double sum = 0.0;
        for (float l : levels) sum += l * v.budget.maxSamples;
        row.meanSamples = sum / static_cast<double>(levels.size());
      } else {
        row.meanSamples = v.samples;
      }
      row.ssaoMs = median(v.ssaoMs);
      row.blurMs = median(v.blurMs);
      row.aoMs = row.ssaoMs + row.blurMs;
      row.frameMs = median(v.frameMs);
      row.aoRatio = row.aoMs > 0.0 ? fullAo / row.aoMs : 0.0;
      row.frameRatio = row.frameMs > 0.0 ? fullFrame / row.frameMs : 0.0;
      row.frameCpuMs = median(v.frameCpuMs);
      row.frameCpuRatio = row.frameCpuMs > 0.0 ? fullCpu / row.frameCpuMs : 0.0;
      row.frames = static_cast<int>(v.frameMs.size());
      row.timingMode = meta_.timingMode;
      row.whiteSpotRawRmse =
          image::rmse({size.x, size.y, v.aoRaw}, {size.x, size.y, full32->aoRaw}, mask);
      const image::GrayView mine{size.x, size.y, v.ao};
      for (std::size_t r = 0; r < refs.size(); ++r) {
        const image::GrayView ref{size.x, size.y, *refs[r]};
        auto global = image::compare(mine, ref);
        auto fov = reference::foveatedErrors(mine, ref, base.gaze.display, gaze.px, mask);
        if (global) row.errors[r].global = *global;
        if (fov) row.errors[r].foveated = *fov;
      }
      if (v.samples == kReferenceSamples || v.method == "gaze" || v.samples == 8)
        (void)writeGray(o_.out / "images" / (tag + "_" + row.label() + ".png"), v.ao, size);
      rows_.push_back(std::move(row));
    }
    const BenchRow& p = rows_[rows_.size() - kGazeScales.size()];
    std::printf(
        "  %s: full-32 AO %.2f ms, frame %.2f ms; GD-SSAO s=1: mean N %.2f, AO ratio %.2f, frame "
        "ratio %.2f, frame CPU ratio %.2f; RMSE vs full-32 %.4f (white spot %.2g, raw %.2g), vs "
        "ray-traced %.4f "
        "(full-32: %.4f)\n",
        gaze.name.c_str(), fullAo, fullFrame, p.meanSamples, p.aoRatio, p.frameRatio,
        p.frameCpuRatio, p.errors[0].global.rmse, p.errors[0].foveated.whiteSpotRmse,
        p.whiteSpotRawRmse, p.errors[2].global.rmse,
        rows_[rows_.size() - kGazeScales.size() - 3].errors[2].global.rmse);
    if (auto ok = writeBenchResults(o_.out, rows_, meta_); !ok)
      std::fprintf(stderr, "fovea bench: %s\n", ok.error().message.c_str());
  }

  Options o_;
  gpu::Context& context_;
  gpu::ShaderLibrary shaders_;
  scene::GpuMeshRegistry meshes_;
  passes::GBufferTextureRegistry textures_;
  std::vector<BenchRow> rows_;
  BenchMeta meta_;
};

core::Result<int> bench(const cli::Args& args, const std::string& command) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach a log as they happen
  auto options = parseOptions(args);
  if (!options) return std::unexpected(options.error());
  options->command = command;
  if (auto used = args.checkAllUsed(); !used) return std::unexpected(used.error());
  auto context = gpu::createHeadlessContext({});
  if (!context) return std::unexpected(context.error());
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());
  installInterruptHandler();
  Bench run(*options, **context);
  auto finished = run.run();
  if (!finished) return std::unexpected(finished.error());
  run.meta().complete = *finished;
  if (auto ok = writeBenchResults(options->out, run.rows(), run.meta()); !ok)
    return std::unexpected(ok.error());
  std::printf("wrote %zu rows to %s (results.csv, results.json, report.md)%s\n", run.rows().size(),
              options->out.string().c_str(), *finished ? "" : " — interrupted, finished rows kept");
  if (*finished && options->plots && !run.rows().empty()) {
    const fs::path script = gpu::shaderRoot().parent_path() / "tools" / "plot_bench.py";
    const std::string plot =
        "/usr/bin/python3 '" + script.string() + "' '" + options->out.string() + "'";
    if (std::system(plot.c_str()) != 0)
      std::fprintf(stderr, "fovea bench: plotting failed (%s)\n", plot.c_str());
  }
  return *finished ? 0 : 130;
}

int runBench(const cli::Args& args) {
  auto code = bench(args, "fovea bench");
  if (!code) return cli::reportError("bench", code.error());
  return *code;
}

const cli::Registration registration{
    "bench",
    "error against run time: --scene S|all --res 1280x720,... --gaze center,corners "
    "[--cameras all|0,1] [--frames N] [--warmup N] [--rays R] --out DIR [--no-plots]",
    runBench,
    {"no-plots"}};

}  // namespace
