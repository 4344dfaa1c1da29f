// multirate_cost: what multi-rate foveated AO (passes/multirate_ao.hpp)
// costs next to GD-SSAO (the paper's gaze mode) and full-frame SSAO-32, on a
// bench scene's camera-0 G-buffer with the gaze at the centre of the paper's
// display (51 x 28.5 cm at 65 cm) rendered at each size, in one process.
// Each run executes every variant's AO chain (AO input, estimator, blur; for
// multi-rate also the tile upload, each rate's SSAO and blur and the
// upsampling) as one render graph on the same imported depth and normals,
// the variants alternating, fenced with glFinish (on llvmpipe the executor
// also fences each pass, to time it); the figure is the median
// wall time, and full-32's over it. Also printed: the CPU classification's
// time (graph setup, not in the chain's figure), the pass times of the last
// run (the executor's fenced timer), and the ideal ratios of
// foveation::aoRateWork. Not a ctest test (timings are never asserted).
//
//   multirate_cost [--size=WxH]... [--runs=N] [--scene=cathedral.json]...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "engine/foveation/ao_rate_tiles.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/program.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tests/bench/one_pass_graph.hpp"
#include "tests/bench/scene_ao_input.hpp"

namespace {

using namespace fovea;

struct Options {
  std::vector<glm::ivec2> sizes;
  int runs = 7;
  std::vector<std::string> scenes;
};

struct Variant {
  std::string name;
  std::function<core::Result<graph::Texture>(graph::RenderGraph&)> add;
  std::unique_ptr<graph::Executor> executor;
  std::vector<double> ms{};
  std::vector<double> estimatorMs{};  // per run: the estimator passes (fenced timer)
};

// The estimator's share of a frame: every pass tagged PassKind::aoEstimator.
double estimatorMs(const gpu::FrameTimings& timings) {
  return passes::aoEstimatorMs(timings).value_or(0.0);
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

bool measure(const Options& o, const std::string& sceneFile, glm::ivec2 size,
             gpu::ShaderLibrary& shaders, const gpu::ContextInfo& info) {
  graph::Executor prepare(info);
  auto in = bench::prepareSceneAoInput(sceneFile, size, shaders, prepare);
  if (!in) return false;
  const foveation::DisplayGeometry display =
      foveation::DisplayGeometry::paper().withRenderSize(size);
  const foveation::FoveaGaze gaze{.positionPx = display.centrePx()};
  auto chain = [&](passes::AoMode mode) {
    return [&, mode](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
      const passes::GdSsaoInputs inputs{.depth = graph.importTexture("depth", *in->depth),
                                        .normals = graph.importTexture("normals", *in->normals),
                                        .projection = in->projection,
                                        .gaze = gaze,
                                        .display = display};
      passes::GdSsaoSettings settings;
      settings.estimator = passes::AoEstimator::hemisphere;
      settings.mode = mode;
      auto out = passes::addGdSsaoPass(graph, shaders, inputs, settings);
      if (!out) return std::unexpected(out.error());
      return out->ao;
    };
  };
  std::vector<Variant> variants;
  variants.push_back({"full-32", chain(passes::AoMode::full), nullptr});
  variants.push_back({"gaze (GD-SSAO)", chain(passes::AoMode::gaze), nullptr});
  variants.push_back({"multi-rate", chain(passes::AoMode::multirate), nullptr});
  for (auto& v : variants) {
    v.executor = std::make_unique<graph::Executor>(info);
    if (!bench::runGraph(*v.executor, size, v.add)) return false;  // warm-up: JIT, pools
  }
  for (int r = 0; r < o.runs; ++r)
    for (auto& v : variants) {
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      if (!bench::runGraph(*v.executor, size, v.add)) return false;
      glFinish();
      v.ms.push_back(msSince(start));
      v.estimatorMs.push_back(estimatorMs(v.executor->timings()));
    }
  // The classification alone, as the AO node's plan runs it per frame.
  std::vector<double> classifyMs;
  foveation::AoRateTiles tiles;
  for (int r = 0; r < o.runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    tiles = foveation::classifyAoRateTiles(display, display.centrePx(), 1.0);
    classifyMs.push_back(msSince(start));
  }
  const foveation::AoRateWork work = foveation::aoRateWork(
      foveation::makeSampleBudget(display, display.centrePx(), foveation::FoveationSettings{}),
      tiles);

  const double fullMs = median(variants[0].ms);
  const double fullEstimatorMs = median(variants[0].estimatorMs);
  std::printf(
      "%s %dx%d, gaze at the centre, %d runs: median fenced wall time of the AO chain; "
      "the estimator's passes alone (fenced pass timer)\n",
      in->name.c_str(), size.x, size.y, o.runs);
  for (const Variant& v : variants) {
    const double ms = median(v.ms), estimator = median(v.estimatorMs);
    std::printf(
        "  %-16s chain %8.2f ms, full-32 / this %5.2fx; estimator %8.2f ms, full-32 / "
        "this %5.2fx\n",
        v.name.c_str(), ms, fullMs / ms, estimator, fullEstimatorMs / estimator);
  }
  std::printf(
      "  ideal (spatial work): gaze %.2fx, multi-rate %.2fx; tiles %d full, %d half, %d "
      "quarter; CPU classification %.2f ms (median)\n",
      work.fullSamples / work.paperSamples, work.fullSamples / work.multiRateSamples,
      tiles.countTiles(1), tiles.countTiles(2), tiles.countTiles(4), median(classifyMs));
  std::printf("  multi-rate passes (last run, fenced):");
  for (const auto& pass : variants[2].executor->timings().passes)
    std::printf(" %s %.2f;", pass.name.c_str(), pass.milliseconds);
  std::printf("\n  gaze passes (last run, fenced):");
  for (const auto& pass : variants[1].executor->timings().passes)
    std::printf(" %s %.2f;", pass.name.c_str(), pass.milliseconds);
  std::printf("\n");
  return true;
}

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* key) -> const char* {
      const std::string k = key;
      return a.rfind(k, 0) == 0 ? a.c_str() + k.size() : nullptr;
    };
    if (const char* v = value("--size=")) {
      glm::ivec2 size;
      if (std::sscanf(v, "%dx%d", &size.x, &size.y) != 2 || size.x < 1 || size.y < 1) return false;
      o.sizes.push_back(size);
    } else if (const char* r = value("--runs=")) {
      o.runs = std::atoi(r);
      if (o.runs < 1) return false;
    } else if (const char* s = value("--scene=")) {
      o.scenes.emplace_back(s);
    } else {
      return false;
    }
  }
  if (o.scenes.empty()) o.scenes = {"cathedral.json"};
  if (o.sizes.empty()) o.sizes = {{1280, 720}, {1920, 1080}};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr, "usage: multirate_cost [--size=WxH]... [--runs=N] [--scene=FILE]...\n");
    return 2;
  }
  auto context = gpu::createHeadlessContext({});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  for (const auto& scene : o.scenes)
    for (const glm::ivec2 size : o.sizes)
      if (!measure(o, scene, size, shaders, (*context)->info())) return 1;
  return 0;
}
