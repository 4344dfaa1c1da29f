// `fovea bench [--scene S|all] [--cameras all|0,1,..] [--res 1280x720,1920x1080]
//  [--gaze center,corners,trace:F] [--frames N] [--warmup N] [--rays R] [--out DIR]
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

#include "engine/core/clock.hpp"
#include "engine/core/parallel.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/shader_source.hpp"
#include "engine/image/image_file.hpp"
#include "engine/passes/composite_frame.hpp"
#include "engine/passes/gbuffer_textures.hpp"
#include "engine/scene/gpu_mesh.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/converged_ssao.hpp"
#include "tools/bench/gbuffer_capture.hpp"
#include "tools/bench/progress.hpp"
#include "tools/bench/scene_options.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;
namespace fs = std::filesystem;

constexpr int kReferenceSamples = 32;  // the paper's full-frame reference
constexpr int kConvergedSamples = 512;
const std::vector<int> kFullSamples{2, 4, 8, 16, 24, 32, 48, 64};
const std::vector<double> kGazeScales{1.0, 1.5, 2.0};

struct Variant {
  std::string method;
  int samples = 0;
  double scale = 0.0;
  // Index into the view's gazes; -1 for full-frame SSAO, which no gaze
  // changes: it is rendered once per view and its rows repeat for each gaze.
  int gaze = -1;
  // A trace's gaze per frame (BenchGaze::path), or null for a fixed gaze.
  const std::vector<passes::FrameGaze>* path = nullptr;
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
  // Full-frame methods: the whole-image errors against each reference, which
  // no gaze changes, computed once per view.
  std::array<image::ErrorMeasures, kReferenceNames.size()> global{};

  std::string label() const { return methodLabel(method, samples, scale); }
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
  std::vector<std::size_t> cameras;  // empty: all
  std::vector<glm::ivec2> resolutions{{1280, 720}};
  std::vector<GazeChoice> gazes;
  int frames = 5, warmup = 1, rays = 256;
  fs::path out = "out/bench";
  fs::path buildDir;
  bool plots = true;
  std::string command;
};

std::vector<Variant> makeVariants(const passes::DeferredFrameSettings& base,
                                  const std::vector<BenchGaze>& gazes,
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
  for (std::size_t g = 0; g < gazes.size(); ++g)
    for (double s : kGazeScales) {
      Variant v;
      v.method = "gaze";
      v.samples = kReferenceSamples;
      v.scale = s;
      v.gaze = static_cast<int>(g);
      v.settings = base;
      v.settings.gaze.gazePx = gazes[g].px;
      if (!gazes[g].path.empty()) v.path = &gazes[g].path;
      v.settings.ao.mode = passes::AoMode::gaze;
      v.settings.ao.foveation.maxSamples = kReferenceSamples;
      v.settings.ao.foveation.scale = s;
      variants.push_back(std::move(v));
    }
  for (auto& v : variants) v.executor = std::make_unique<graph::Executor>(info);
  return variants;
}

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
      // The previous scene's GPU meshes and textures are not needed again.
      meshes_ = scene::GpuMeshRegistry{};
      textures_ = passes::GBufferTextureRegistry{};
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

  // References and full-frame SSAO depend on the view only: made once for all
  // gazes; GD-SSAO for every gaze is rendered interleaved with them.
  core::Result<bool> runView(LoadedScene& loaded, std::size_t cameraIndex, glm::ivec2 size) {
    const ChosenCamera camera = sceneCamera(loaded, cameraIndex);
    const ViewSetup setup = makeViewSetup(camera, size);
    const std::string tag = loaded.name + "_cam" + std::to_string(cameraIndex) + "_" +
                            std::to_string(size.x) + "x" + std::to_string(size.y);
    core::Stopwatch phase;
    std::array<double, 5> seconds{};  // G-buffer, ray tracing, 512-sample SSAO, frames, metrics
    graph::Executor captureExecutor(context_.info());
    auto gbuffer = captureGBuffer(loaded, setup, shaders_, captureExecutor);
    if (!gbuffer) return std::unexpected(gbuffer.error());
    seconds[0] = phase.elapsedSec();

    passes::DeferredFrameSettings base;
    base.ao.mode = passes::AoMode::full;
    base.gbuffer.useTextures = loaded.textured;
    base.lighting.specular = loaded.specular;
    std::printf("%s: references (%d rays per pixel, %d-sample SSAO)\n", tag.c_str(), o_.rays,
                kConvergedSamples);
    phase.restart();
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
    seconds[1] = phase.elapsedSec();
    phase.restart();
    auto converged =
        convergedSsao(gbuffer->view(), setup.projection, base.ao.ssao, base.ao.blurSettings,
                      kConvergedSamples, core::hardwareThreads());
    if (!converged) return std::unexpected(converged.error());
    if (interrupted()) return false;
    seconds[2] = phase.elapsedSec();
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
    const std::vector<BenchGaze> gazes =
        placeGazes(o_.gazes, base.gaze.display, o_.warmup + o_.frames);

    phase.restart();
    std::vector<Variant> variants = makeVariants(base, gazes, context_.info());
    auto rendered = renderVariants(loaded, setup, variants);
    if (!rendered || !*rendered) return rendered;
    seconds[3] = phase.elapsedSec();

    phase.restart();
    for (const auto& v : variants)
      if (v.gaze < 0 && (v.samples == kReferenceSamples || v.samples == 8))
        (void)writeGray(o_.out / "images" / (tag + "_" + v.label() + ".png"), v.ao, size);
    const Variant& full32 = *std::find_if(variants.begin(), variants.end(), [](const Variant& v) {
      return v.gaze < 0 && v.samples == kReferenceSamples;
    });
    const References refs{&full32.ao, &convergedTop, &tracedTop};
    fullFrameErrors(variants, refs, size);
    for (std::size_t g = 0; g < gazes.size(); ++g)
      appendRows(loaded.name, cameraIndex, size, tag, base.gaze.display, gazes[g],
                 static_cast<int>(g), variants, refs);
    seconds[4] = phase.elapsedSec();
    std::printf(
        "  %s took %.1f s: G-buffer %.1f s, ray-traced AO %.1f s, %d-sample SSAO %.1f s, %zu "
        "frames %.1f s, metrics %.1f s\n",
        tag.c_str(), seconds[0] + seconds[1] + seconds[2] + seconds[3] + seconds[4], seconds[0],
        seconds[1], kConvergedSamples, seconds[2], variants.size() * (o_.warmup + o_.frames),
        seconds[3], seconds[4]);
    if (auto ok = writeBenchResults(o_.out, rows_, meta_); !ok)
      std::fprintf(stderr, "fovea bench: %s\n", ok.error().message.c_str());
    return true;
  }

  using References = std::array<const std::vector<float>*, kReferenceNames.size()>;

  core::Result<bool> renderVariants(LoadedScene& loaded, const ViewSetup& setup,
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

  // Whole-image errors of the full-frame methods, on all cores.
  static void fullFrameErrors(std::vector<Variant>& variants, const References& refs,
                              glm::ivec2 size) {
    std::vector<std::pair<Variant*, std::size_t>> pairs;
    for (auto& v : variants)
      if (v.gaze < 0)
        for (std::size_t r = 0; r < refs.size(); ++r) pairs.emplace_back(&v, r);
    core::parallelFor(pairs.size(), core::hardwareThreads(), [&](std::size_t i) {
      auto [v, r] = pairs[i];
      if (auto e = image::compare({size.x, size.y, v->ao}, {size.x, size.y, *refs[r]}))
        v->global[r] = *e;
    });
  }

  // The white spot (1 where N(E) = Nmax) and N(E)/Nmax of a GD-SSAO variant.
  static std::pair<std::vector<float>, std::vector<float>> whiteSpot(const Variant& v,
                                                                     glm::ivec2 size) {
    const auto counts = foveation::sampleCountMap(v.budget, size.x, size.y);
    std::vector<float> mask(counts.size()), level(counts.size());
    for (std::size_t i = 0; i < counts.size(); ++i) {
      mask[i] = counts[i] >= v.budget.maxSamples ? 1.0f : 0.0f;
      level[i] = static_cast<float>(counts[i]) / static_cast<float>(v.budget.maxSamples);
    }
    return {mask, level};
  }

  // One row per method for one gaze: the full-frame methods (their foveated
  // errors measured around this gaze, inside GD-SSAO s=1's white spot) and
  // this gaze's GD-SSAO variants.
  void appendRows(const std::string& sceneName, std::size_t cameraIndex, glm::ivec2 size,
                  const std::string& viewTag, const foveation::DisplayGeometry& display,
                  const BenchGaze& gaze, int gazeIndex, const std::vector<Variant>& variants,
                  const References& refs) {
    const std::string tag = viewTag + "_" + gaze.name;
    std::vector<const Variant*> methods;
    const Variant* full32 = nullptr;
    const Variant* paper = nullptr;
    for (const auto& v : variants) {
      if (v.gaze >= 0 && v.gaze != gazeIndex) continue;
      methods.push_back(&v);
      if (v.gaze < 0 && v.samples == kReferenceSamples) full32 = &v;
      if (v.gaze >= 0 && v.scale == 1.0) paper = &v;
      if (v.gaze >= 0)
        (void)writeGray(o_.out / "images" / (tag + "_" + v.label() + ".png"), v.ao, size);
    }
    const auto [paperMask, paperLevels] = whiteSpot(*paper, size);
    (void)writeGray(o_.out / "images" / (tag + "_roi.png"), paperLevels, size);

    // Each image low-passed once (the filter is linear): references first.
    const reference::FoveationField field(display, gaze.px);
    std::vector<const std::vector<float>*> images(refs.begin(), refs.end());
    for (const Variant* v : methods) images.push_back(&v->ao);
    std::vector<std::vector<double>> lowPassed(images.size());
    core::parallelFor(images.size(), core::hardwareThreads(), [&](std::size_t i) {
      lowPassed[i] = field.lowPass(image::GrayView{size.x, size.y, *images[i]});
    });

    const double fullAo = median(full32->ssaoMs) + median(full32->blurMs);
    const double fullFrame = median(full32->frameMs);
    const double fullCpu = median(full32->frameCpuMs);
    std::vector<BenchRow> rows(methods.size());
    core::parallelFor(methods.size(), core::hardwareThreads(), [&](std::size_t m) {
      const Variant& v = *methods[m];
      BenchRow& row = rows[m];
      row.scene = sceneName;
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
      if (v.gaze >= 0) {
        const auto [ownMask, levels] = whiteSpot(v, size);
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
        if (v.gaze < 0) {
          row.errors[r].global = v.global[r];
        } else if (auto global = image::compare(mine, ref)) {
          row.errors[r].global = *global;
        }
        if (auto fov = reference::foveatedErrors(mine, ref, lowPassed[refs.size() + m],
                                                 lowPassed[r], field, mask))
          row.errors[r].foveated = *fov;
      }
    });
    const auto find = [&](const std::string& label) {
      return *std::find_if(rows.begin(), rows.end(),
                           [&](const BenchRow& r) { return r.label() == label; });
    };
    const BenchRow p = find("gaze-s1");
    const BenchRow f = find("full-32");
    std::printf(
        "  %s: full-32 AO %.2f ms, frame %.2f ms; GD-SSAO s=1: mean N %.2f, AO ratio %.2f, frame "
        "ratio %.2f, frame CPU ratio %.2f; RMSE vs full-32 %.4f (white spot %.2g, raw %.2g), vs "
        "ray-traced %.4f (full-32: %.4f)\n",
        gaze.name.c_str(), fullAo, fullFrame, p.meanSamples, p.aoRatio, p.frameRatio,
        p.frameCpuRatio, p.errors[0].global.rmse, p.errors[0].foveated.whiteSpotRmse,
        p.whiteSpotRawRmse, p.errors[2].global.rmse, f.errors[2].global.rmse);
    for (auto& row : rows) rows_.push_back(std::move(row));
  }

  Options o_;
  gpu::Context& context_;
  gpu::ShaderLibrary shaders_;
  scene::GpuMeshRegistry meshes_;
  passes::GBufferTextureRegistry textures_;
  std::vector<BenchRow> rows_;
  BenchMeta meta_;
};

// The options as typed where reading them takes more than CLI11 does:
// the scene list, and the gazes with their trace files.
struct CommandLine {
  Options options;
  std::string scene = "all";
  std::string gaze = "center";
  bool noPlots = false;
};

// --cameras all|0,1,…: empty for all.
core::Result<std::vector<std::size_t>> readCameraList(std::string_view text) {
  std::vector<std::size_t> cameras;
  if (text == "all") return cameras;
  for (const auto& item : cli::splitList(text)) {
    auto n = cli::parseWholeNumber(item, 0);
    if (!n) return core::fail("expected all or camera indices such as 0,2, found \"", text, "\"");
    cameras.push_back(static_cast<std::size_t>(*n));
  }
  if (cameras.empty())
    return core::fail("expected all or camera indices such as 0,2, found \"", text, "\"");
  return cameras;
}

// --res 1280x720,1920x1080.
core::Result<std::vector<glm::ivec2>> readSizeList(std::string_view text) {
  std::vector<glm::ivec2> sizes;
  for (const auto& item : cli::splitList(text)) {
    auto size = cli::parseSize(item);
    if (!size) return std::unexpected(size.error());
    sizes.push_back(*size);
  }
  if (sizes.empty()) return std::unexpected(cli::parseSize(text).error());
  return sizes;
}

core::Result<Options> readOptions(const CommandLine& given) {
  Options o = given.options;
  if (given.scene == "all") {
    const fs::path dir = gpu::shaderRoot().parent_path() / "assets" / "scenes";
    o.scenes = {dir / "cathedral.json", dir / "dragon_box.json"};
  } else {
    for (const auto& s : cli::splitList(given.scene)) o.scenes.emplace_back(s);
  }
  // Read now, trace files included, so a typo fails before minutes of work.
  auto gazes = readGazeChoices(given.gaze);
  if (!gazes) return std::unexpected(gazes.error());
  o.gazes = std::move(*gazes);
  o.plots = !given.noPlots;
  o.buildDir = fs::absolute(o.buildDir);
  return o;
}

core::Result<int> bench(const CommandLine& given, const std::string& commandLine) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach a log as they happen
  auto options = readOptions(given);
  if (!options) return std::unexpected(options.error());
  options->command = commandLine;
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

cli::Run declareBench(CLI::App& app) {
  auto given = std::make_shared<CommandLine>();
  Options& o = given->options;
  app.add_option("--scene", given->scene, "scene files, or all: the cathedral and the dragon")
      ->type_name("S.json,...|all");
  cli::addRead(app, "--cameras", o.cameras, readCameraList, "the scenes' cameras (default: all)",
               "all|0,1,...");
  cli::addRead(app, "--res", o.resolutions, readSizeList, "render sizes", "WxH,...");
  app.add_option("--gaze", given->gaze,
                 "where GD-SSAO looks: the centre, the four corners, or a recorded gaze trace")
      ->type_name("center,corners,trace:F");
  cli::addWholeNumber(app, "--frames", o.frames, 1, 1 << 20, "frames timed per method");
  cli::addWholeNumber(app, "--warmup", o.warmup, 0, 1 << 20, "frames before the timed ones");
  cli::addWholeNumber(app, "--rays", o.rays, 1, 1 << 20, "rays per pixel of the ray-traced AO",
                      "R");
  app.add_option("--out", o.out, "the folder for results, report and images")->type_name("DIR");
  app.add_flag("--no-plots", given->noPlots, "skip tools/plot_bench.py");
  addBuildDirOption(app, o.buildDir);
  return [given](const std::string& commandLine) {
    auto code = bench(*given, commandLine);
    if (!code) return cli::reportError("bench", code.error());
    return *code;
  };
}

const cli::Registration registration{"bench", "error against run time (docs/bench.md)",
                                     declareBench};

}  // namespace
