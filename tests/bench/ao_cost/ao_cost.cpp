// ao_cost: what the horizon-based estimator (GTAO) costs next to the paper's
// hemisphere SSAO at the same budgets, on the real cathedral and dragon-box
// G-buffers, in one process. Each run executes every variant's pass (a
// one-pass render graph reading the same prepared AO input), alternating,
// fenced with glFinish; the figure is the median wall time and its ratio to
// SSAO-32's. Not a ctest test (timings are never asserted); the smoke run
// only checks it runs.
//
//   ao_cost [--size=WxH] [--runs=N] [--scene=cathedral.json]... [--samples=N]...
//           [--gtao-shaders=DIR]
//
// --gtao-shaders=DIR also times DIR's gtao.frag (an A/B of shader changes).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/gtao.hpp"
#include "engine/passes/ssao.hpp"
#include "tests/bench/one_pass_graph.hpp"
#include "tests/bench/scene_ao_input.hpp"

namespace {

using namespace fovea;

struct Options {
  glm::ivec2 size{1280, 720};
  int runs = 9;
  std::vector<std::string> scenes;
  std::vector<int> samples;
  std::optional<std::filesystem::path> gtaoShaders;
};

struct Variant {
  std::string name;
  std::function<core::Result<graph::Texture>(graph::RenderGraph&)> add;
  std::vector<double> ms{};
};

using bench::makeTexture;
using bench::runGraph;

passes::SsaoSettings ssaoSettings(int samples) {
  passes::SsaoSettings s;
  s.kernelSize = samples;
  s.sampleCount = samples;
  return s;
}

passes::GtaoSettings gtaoSettings(int samples) {
  passes::GtaoSettings s;
  s.sampleCount = samples;
  return s;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

bool measureScene(const Options& o, const std::string& sceneFile, gpu::ShaderLibrary& shaders,
                  gpu::ShaderLibrary* otherShaders, graph::Executor& executor) {
  const glm::ivec2 size = o.size;
  auto in = bench::prepareSceneAoInput(sceneFile, size, shaders, executor);
  if (!in) return false;

  std::vector<Variant> variants;
  for (int n : o.samples) {
    variants.push_back({"ssao-" + std::to_string(n),
                        [&, n](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
                          auto s = passes::addSsaoPass(
                              graph, shaders,
                              {graph.importTexture("ao input", *in->aoInput), in->projection},
                              ssaoSettings(n));
                          if (!s) return std::unexpected(s.error());
                          return s->ao;
                        }});
    const auto gtao = [&, n](gpu::ShaderLibrary& library) {
      return [&, n](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
        auto s = passes::addGtaoPass(
            graph, library, {graph.importTexture("ao input", *in->aoInput), in->projection},
            gtaoSettings(n));
        if (!s) return std::unexpected(s.error());
        return s->ao;
      };
    };
    variants.push_back({"gtao-" + std::to_string(n), gtao(shaders)});
    if (otherShaders)
      variants.push_back({"gtao-" + std::to_string(n) + " (other)", gtao(*otherShaders)});
  }
  for (auto& v : variants)  // warm-up: shader JIT, pools
    if (!runGraph(executor, size, v.add)) return false;
  for (int r = 0; r < o.runs; ++r)
    for (auto& v : variants) {
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      if (!runGraph(executor, size, v.add)) return false;
      glFinish();
      v.ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
  const auto reference = std::find_if(variants.begin(), variants.end(),
                                      [](const Variant& v) { return v.name == "ssao-32"; });
  const double referenceMs = reference != variants.end() ? median(reference->ms) : 0.0;
  std::printf("%s %dx%d, %d runs, median fenced wall time\n", in->name.c_str(), size.x, size.y,
              o.runs);
  for (const Variant& v : variants) {
    const double ms = median(v.ms);
    if (referenceMs > 0.0)
      std::printf("  %-22s %8.2f ms   %5.2f x ssao-32's time\n", v.name.c_str(), ms,
                  ms / referenceMs);
    else
      std::printf("  %-22s %8.2f ms\n", v.name.c_str(), ms);
  }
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
      if (std::sscanf(v, "%dx%d", &o.size.x, &o.size.y) != 2 || o.size.x < 1 || o.size.y < 1)
        return false;
    } else if (const char* r = value("--runs=")) {
      o.runs = std::atoi(r);
      if (o.runs < 1) return false;
    } else if (const char* s = value("--scene=")) {
      o.scenes.emplace_back(s);
    } else if (const char* n = value("--samples=")) {
      o.samples.push_back(std::atoi(n));
      if (o.samples.back() < 1 || o.samples.back() > 64) return false;
    } else if (const char* d = value("--gtao-shaders=")) {
      o.gtaoShaders = d;
    } else {
      return false;
    }
  }
  if (o.scenes.empty()) o.scenes = {"cathedral.json", "dragon_box.json"};
  if (o.samples.empty()) o.samples = {32};
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parse(argc, argv, o)) {
    std::fprintf(stderr,
                 "usage: ao_cost [--size=WxH] [--runs=N] [--scene=FILE]... [--samples=N]... "
                 "[--gtao-shaders=DIR]\n");
    return 2;
  }
  auto context = gpu::createHeadlessContext({});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  std::optional<gpu::ShaderLibrary> other;
  if (o.gtaoShaders) other.emplace(*o.gtaoShaders);
  graph::Executor executor((*context)->info());
  for (const auto& scene : o.scenes)
    if (!measureScene(o, scene, shaders, other ? &*other : nullptr, executor)) return 1;
  return 0;
}
