// `fovea bench [--scene S|all] [--cameras all|0,1,..] [--res 1280x720,1920x1080]
//  [--gaze center,corners,trace:F,observer[:SEED]] [--frames N] [--warmup N] [--rays R] [--out DIR]
//  [--estimators hemisphere,gtao] [--no-plots] [--timing-only] [--build-dir DIR]`:
// error against run time (docs/bench.md). For each scene, camera, resolution
// and gaze it renders the deferred frame, for each AO estimator (hemisphere
// SSAO, GTAO), full-frame at n = 2 … 64 samples and gaze-dependent at
// s = 1, 1.5, 2 (and at s = 1 with Nmax = 8 … 24),
// interleaved in one process, takes the median time of the AO pass, the blur
// and the frame over N frames after the warm-up, and measures each method's AO
// against full 32-sample SSAO (the paper's reference), converged 512-sample
// SSAO, ray-traced AO and the screen-space ground truth (height-field AO),
// as AO and in JND of the displayed frame. Writes
// results.csv/json and report.md after every configuration (atomically), AO
// images, and plots through tools/plot_bench.py. Ctrl-C keeps finished rows.
// --timing-only times the same methods the same way and stops there: ms per
// pass and the ratios to full-32, printed and in timing.csv/timing.md.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string_view>

#include "engine/gpu/debug.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/shader_source.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "tools/bench/bench_gazes.hpp"
#include "tools/bench/bench_options.hpp"
#include "tools/bench/bench_results.hpp"
#include "tools/bench/bench_run.hpp"
#include "tools/bench/bench_timing.hpp"
#include "tools/bench/progress.hpp"
#include "tools/bench/scene_options.hpp"
#include "tools/cli.hpp"
#include "tools/cli_options.hpp"

namespace {

using namespace fovea;
using namespace fovea::tools;
using namespace fovea::tools::bench;
namespace fs = std::filesystem;

// The options as typed where reading them takes more than CLI11 does:
// the scene list, the gazes with their trace files, and the estimators.
struct CommandLine {
  Options options;
  std::string scene = "all";
  std::string gaze = "center";
  std::string estimators = "hemisphere,gtao";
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

// --estimators hemisphere,gtao.
core::Result<std::vector<passes::AoEstimator>> readEstimatorList(std::string_view text) {
  std::vector<passes::AoEstimator> estimators;
  for (const auto& item : cli::splitList(text)) {
    auto estimator = passes::parseAoEstimator(item);
    if (!estimator)
      return core::fail("expected estimators among hemisphere,gtao, found \"", item, "\"");
    if (std::find(estimators.begin(), estimators.end(), *estimator) == estimators.end())
      estimators.push_back(*estimator);
  }
  if (estimators.empty())
    return core::fail("expected estimators among hemisphere,gtao, found \"", text, "\"");
  return estimators;
}

core::Result<Options> readOptions(const CommandLine& given) {
  Options o = given.options;
  auto estimators = readEstimatorList(given.estimators);
  if (!estimators) return core::fail("--estimators: ", estimators.error().message);
  o.estimators = std::move(*estimators);
  // Every method is measured against full-frame 32-sample hemisphere SSAO
  // (the paper's reference): only a timing run can do without it.
  if (!o.timingOnly && std::find(o.estimators.begin(), o.estimators.end(),
                                 passes::AoEstimator::hemisphere) == o.estimators.end())
    return core::fail(
        "--estimators: a run with references needs hemisphere (its full-32 is the "
        "paper's reference every method is compared with); time gtao alone with "
        "--timing-only");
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

core::Result<int> runBench(const CommandLine& given, const std::string& commandLine) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines reach a log as they happen
  auto options = readOptions(given);
  if (!options) return std::unexpected(options.error());
  options->command = commandLine;
  auto context = gpu::createHeadlessContext({});
  if (!context) return std::unexpected(context.error());
  gpu::enableDebugOutput();  // a GL error fails the run (tools/main.cpp)
  std::printf("context: %s\n", gpu::describe((*context)->info()).c_str());
  installInterruptHandler();
  Bench run(*options, **context);
  auto finished = run.run();
  if (!finished) return std::unexpected(finished.error());
  run.meta().complete = *finished;
  if (options->timingOnly) {
    if (auto ok = writeTimingResults(options->out, run.timingRows(), run.meta()); !ok)
      return std::unexpected(ok.error());
    std::printf("wrote %zu rows to %s (timing.csv, timing.md)%s\n", run.timingRows().size(),
                options->out.string().c_str(),
                *finished ? "" : " — interrupted, finished rows kept");
    return *finished ? 0 : 130;
  }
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
                 "where GD-SSAO looks: the centre, the four corners, a recorded gaze trace, or "
                 "the synthetic observer at 30 frames per second (a still-camera sequence)")
      ->type_name("center,corners,trace:F,observer[:SEED]");
  app.add_option("--estimators", given->estimators,
                 "the AO estimators whose methods are run (default: both)")
      ->type_name("hemisphere,gtao");
  cli::addWholeNumber(app, "--frames", o.frames, 1, 1 << 20, "frames timed per method");
  cli::addWholeNumber(app, "--warmup", o.warmup, 0, 1 << 20, "frames before the timed ones");
  cli::addWholeNumber(app, "--rays", o.rays, 1, 1 << 20, "rays per pixel of the ray-traced AO",
                      "R");
  app.add_option("--out", o.out, "the folder for results, report and images")->type_name("DIR");
  app.add_flag("--no-plots", given->noPlots, "skip tools/plot_bench.py");
  app.add_flag("--timing-only", o.timingOnly,
               "only time the methods (ms per pass, ratios to full-32): no references, error "
               "metrics, JND or images; writes timing.csv and timing.md");
  addBuildDirOption(app, o.buildDir);
  return [given](const std::string& commandLine) {
    auto code = runBench(*given, commandLine);
    if (!code) return cli::reportError("bench", code.error());
    return *code;
  };
}

const cli::Registration registration{"bench", "error against run time (docs/bench.md)",
                                     declareBench};

}  // namespace
