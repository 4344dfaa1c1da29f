// temporal_cost: what the AO temporal accumulation pass (passes/ao_temporal.hpp)
// costs next to the SSAO pass it follows, on the cathedral's camera-0
// G-buffer with the gaze at the centre of the paper's display, in one
// process: each variant is a one-pass graph on the same imported AO input
// (SSAO full-32, SSAO with the gaze budget, and the temporal pass on the
// gaze SSAO's output with a static camera, so every pixel takes the
// accumulation branch); then two chains, gaze SSAO + the temporal pass, and
// the same with frameSampleDivisor 4 (ao reproject, the reduced SSAO, the
// temporal pass). The variants alternate, each run fenced with glFinish;
// the figure is the median wall time. Not a ctest test.
//
//   temporal_cost [--size=WxH]... [--runs=N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/passes/ao_temporal.hpp"
#include "engine/passes/ssao.hpp"
#include "tests/bench/one_pass_graph.hpp"
#include "tests/bench/scene_ao_input.hpp"

namespace {

using namespace fovea;

struct Variant {
  std::string name;
  std::function<core::Result<graph::Texture>(graph::RenderGraph&)> add;
  std::vector<double> ms{};
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

bool measure(glm::ivec2 size, int runs, gpu::ShaderLibrary& shaders, const gpu::ContextInfo& info) {
  graph::Executor executor(info);
  auto in = bench::prepareSceneAoInput("cathedral.json", size, shaders, executor);
  if (!in) return false;
  auto gazeAo = bench::makeTexture("gaze ao", size, gpu::TextureFormat::r16f);
  if (!gazeAo) return false;
  const foveation::DisplayGeometry display =
      foveation::DisplayGeometry::paper().withRenderSize(size);
  const foveation::SampleBudget budget =
      foveation::makeSampleBudget(display, display.centrePx(), foveation::FoveationSettings{});
  unsigned frame = 0;
  auto ssao = [&](bool gaze) {
    return [&, gaze](graph::RenderGraph& graph) {
      passes::SsaoSettings s;
      if (gaze) s.budget = budget;
      s.frameIndex = frame;
      auto out = passes::addSsaoPass(
          graph, shaders, {graph.importTexture("ao input", *in->aoInput), in->projection}, s);
      return out ? core::Result<graph::Texture>(out->ao) : std::unexpected(out.error());
    };
  };
  // The gaze SSAO's AO, the temporal pass's input.
  if (!bench::runGraph(executor, size, ssao(true), gazeAo.get())) return false;
  passes::AoHistory history;
  passes::AoTemporalSettings temporal;
  temporal.enabled = true;
  auto accumulate = [&](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
    passes::AoTemporalInputs inputs;
    inputs.ao = graph.importTexture("ao", *gazeAo);
    inputs.aoInput = graph.importTexture("ao input", *in->aoInput);
    inputs.projection = in->projection;
    inputs.budget = budget;
    auto out = passes::addAoTemporalPass(graph, shaders, inputs, temporal, history);
    if (!out) return std::unexpected(out.error());
    return out->ao;
  };
  // The chains: gaze SSAO then the temporal pass, and with frameSampleDivisor
  // 4 (ao reproject, the reduced SSAO, the temporal pass), each with its own
  // history (static camera: after 3 frames the periphery takes N/4).
  passes::AoHistory chainHistory[2];
  auto chain = [&](int divisor) {
    return [&, divisor](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
      passes::AoTemporalSettings t = temporal;
      t.frameSampleDivisor = divisor;
      passes::AoHistory& h = chainHistory[divisor > 1 ? 1 : 0];
      passes::AoTemporalInputs inputs;
      inputs.aoInput = graph.importTexture("ao input", *in->aoInput);
      inputs.projection = in->projection;
      inputs.budget = budget;
      passes::SsaoInputs ssaoInputs{inputs.aoInput, in->projection};
      if (divisor > 1) {
        auto count = passes::addAoReprojectPass(graph, shaders, inputs, t, h);
        if (!count) return std::unexpected(count.error());
        inputs.historyCount = *count;
        ssaoInputs.reduction = passes::aoFrameReduction(*count, inputs, t);
      }
      passes::SsaoSettings s;
      s.budget = budget;
      s.frameIndex = h.frameIndex();
      auto ao = passes::addSsaoPass(graph, shaders, ssaoInputs, s);
      if (!ao) return std::unexpected(ao.error());
      inputs.ao = ao->ao;
      auto out = passes::addAoTemporalPass(graph, shaders, inputs, t, h);
      if (!out) return std::unexpected(out.error());
      return out->ao;
    };
  };
  std::vector<Variant> variants;
  variants.push_back({"ssao full-32", ssao(false)});
  variants.push_back({"ssao gaze", ssao(true)});
  variants.push_back({"ao temporal", accumulate});
  variants.push_back({"gaze + temporal", chain(1)});
  variants.push_back({"gaze/4 + temporal", chain(4)});
  // Warm-up: JIT, pools, and the histories past the reduction's start.
  for (int w = 0; w < 4; ++w)
    for (auto& v : variants)
      if (!bench::runGraph(executor, size, v.add)) return false;
  for (int r = 0; r < runs; ++r)
    for (auto& v : variants) {
      ++frame;
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      if (!bench::runGraph(executor, size, v.add)) return false;
      glFinish();
      v.ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
  std::printf("cathedral %dx%d, gaze at the centre, %d runs, %s: median fenced wall time\n", size.x,
              size.y, runs, info.renderer.c_str());
  const double temporalMs = median(variants[2].ms);
  for (const Variant& v : variants) {
    const double ms = median(v.ms);
    std::printf("  %-18s %8.2f ms; temporal pass / this %5.2f; this / ssao gaze %5.2f\n",
                v.name.c_str(), ms, temporalMs / ms, ms / median(variants[1].ms));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<glm::ivec2> sizes;
  int runs = 9;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    glm::ivec2 size;
    if (std::sscanf(a.c_str(), "--size=%dx%d", &size.x, &size.y) == 2 && size.x > 0 && size.y > 0) {
      sizes.push_back(size);
    } else if (a.rfind("--runs=", 0) == 0 && std::atoi(a.c_str() + 7) > 0) {
      runs = std::atoi(a.c_str() + 7);
    } else {
      std::fprintf(stderr, "usage: temporal_cost [--size=WxH]... [--runs=N]\n");
      return 2;
    }
  }
  if (sizes.empty()) sizes = {{1280, 720}};
  auto context = gpu::createHeadlessContext({});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  for (const glm::ivec2 size : sizes)
    if (!measure(size, runs, shaders, (*context)->info())) return 1;
  return 0;
}
