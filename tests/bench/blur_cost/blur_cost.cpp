// blur_cost: what the bilateral AO blur costs next to the full-frame 32-sample
// SSAO pass, on the real cathedral and dragon-box G-buffers, in one process.
// Each run executes the blur pass and the SSAO pass (each as a one-pass
// render graph reading the same prepared textures), alternating, fenced with
// glFinish; the figure is the median wall time. Not a ctest test (timings are
// never asserted); the smoke run only checks it runs.
//
//   blur_cost [--size=WxH] [--runs=N] [--scene=cathedral.json]...
//             [--variant=BWxBH/GWxGH]... [--old-shaders=DIR]
//
// --variant also times shaders/bilateral_blur.comp with other block and work
// group sizes (BLOCK_WIDTH × BLOCK_HEIGHT pixels per invocation, GROUP_WIDTH ×
// GROUP_HEIGHT invocations per group). --old-shaders=DIR times DIR's
// bilateral_blur.frag, the fragment blur that read depth and octahedral
// normals (removed after 826927c: `git worktree add /tmp/old 826927c`, then
// --old-shaders=/tmp/old/shaders), and reports every blur's max |diff| from
// it; without it the diffs are from the blur pass.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/compute.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/fullscreen_triangle.hpp"
#include "engine/gpu/headless_context.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/bilateral_blur.hpp"
#include "engine/passes/ssao.hpp"
#include "tests/bench/one_pass_graph.hpp"
#include "tests/bench/scene_ao_input.hpp"

namespace {

using namespace fovea;

struct Options {
  glm::ivec2 size{1280, 720};
  int runs = 9;
  std::vector<std::string> scenes;
  std::vector<std::pair<glm::ivec2, glm::ivec2>> variants;  // block, group
  std::optional<std::filesystem::path> oldShaders;
};

struct Variant {
  std::string name;
  std::function<bool()> run;
  const gpu::Texture2D* out = nullptr;  // null: not a blur
  std::vector<double> ms{};
};

using bench::makeTexture;
using bench::runGraph;

bool measureScene(const Options& o, const std::string& sceneFile, gpu::ShaderLibrary& shaders,
                  graph::Executor& executor) {
  const glm::ivec2 size = o.size;
  auto in = bench::prepareSceneAoInput(sceneFile, size, shaders, executor);
  if (!in) return false;
  auto raw = makeTexture("raw ao", size, gpu::TextureFormat::r16f);
  if (!raw) return false;
  const bool prepared = runGraph(
      executor, size,
      [&](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
        auto ssao = passes::addSsaoPass(
            graph, shaders, {graph.importTexture("ao input", *in->aoInput), in->projection}, {});
        if (!ssao) return std::unexpected(ssao.error());
        return ssao->ao;
      },
      raw.get());
  if (!prepared) return false;

  std::vector<std::unique_ptr<gpu::Texture2D>> outs;
  std::vector<Variant> variants;
  const passes::BilateralBlurSettings blur;
  const float cosThreshold = static_cast<float>(
      std::cos(static_cast<double>(blur.normalThresholdDeg) * std::numbers::pi / 180.0));

  outs.push_back(makeTexture("blur out", size, gpu::TextureFormat::r16f));
  gpu::Texture2D* passOut = outs.back().get();
  variants.push_back({"blur pass",
                      [&, passOut] {
                        return runGraph(
                            executor, size,
                            [&](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
                              auto b = passes::addBilateralBlurPass(
                                  graph, shaders,
                                  {graph.importTexture("raw ao", *raw),
                                   graph.importTexture("ao input", *in->aoInput), in->projection},
                                  blur);
                              if (!b) return std::unexpected(b.error());
                              return b->ao;
                            },
                            passOut);
                      },
                      passOut});
  variants.push_back(
      {"ssao full-32", [&] {
         return runGraph(executor, size,
                         [&](graph::RenderGraph& graph) -> core::Result<graph::Texture> {
                           auto s = passes::addSsaoPass(
                               graph, shaders,
                               {graph.importTexture("ao input", *in->aoInput), in->projection}, {});
                           if (!s) return std::unexpected(s.error());
                           return s->ao;
                         });
       }});

  for (const auto& [block, group] : o.variants) {
    gpu::ShaderProgramDesc desc{.name = "blur variant",
                                .computePath = "bilateral_blur.comp",
                                .defines = {{"BLOCK_WIDTH", std::to_string(block.x)},
                                            {"BLOCK_HEIGHT", std::to_string(block.y)},
                                            {"GROUP_WIDTH", std::to_string(group.x)},
                                            {"GROUP_HEIGHT", std::to_string(group.y)}}};
    auto program = shaders.program(desc);
    if (!program) {
      std::fprintf(stderr, "%s\n", program.error().message.c_str());
      return false;
    }
    outs.push_back(makeTexture("variant out", size, gpu::TextureFormat::r16f));
    gpu::Texture2D* out = outs.back().get();
    const gpu::Program* p = *program;
    p->set("projection", in->projection);
    p->set("relativeDepthThreshold", blur.relativeDepthThreshold);
    p->set("normalCosThreshold", cosThreshold);
    char name[64];
    std::snprintf(name, sizeof name, "block %dx%d group %dx%d", block.x, block.y, group.x, group.y);
    variants.push_back({name,
                        [&, p, out, block, group] {
                          glBindTextureUnit(0, raw->id());
                          glBindTextureUnit(1, in->aoInput->id());
                          gpu::bindImage(0, *out, gpu::ImageAccess::write);
                          p->use();
                          gpu::dispatchCovering(size, group * block);
                          return true;
                        },
                        out});
  }

  std::optional<gpu::ShaderLibrary> oldLibrary;
  std::optional<gpu::Framebuffer> oldFramebuffer;
  gpu::FullscreenTriangle triangle;
  if (o.oldShaders) {
    oldLibrary.emplace(*o.oldShaders);
    auto program = oldLibrary->program(gpu::fullscreenProgram("old blur", "bilateral_blur.frag"));
    if (!program) {
      std::fprintf(stderr, "%s\n", program.error().message.c_str());
      return false;
    }
    outs.push_back(makeTexture("old out", size, gpu::TextureFormat::r16f));
    gpu::Texture2D* out = outs.back().get();
    auto fb = gpu::Framebuffer::create("old blur", {out}, nullptr);
    if (!fb) return false;
    oldFramebuffer.emplace(std::move(*fb));
    const gpu::Program* p = *program;
    p->set("projection", in->projection);
    p->set("relativeDepthThreshold", blur.relativeDepthThreshold);
    p->set("normalCosThreshold", cosThreshold);
    variants.push_back({"old fragment blur",
                        [&, p] {
                          oldFramebuffer->bind();
                          glViewport(0, 0, size.x, size.y);
                          glBindTextureUnit(0, raw->id());
                          glBindTextureUnit(1, in->depth->id());
                          glBindTextureUnit(2, in->normals->id());
                          p->use();
                          triangle.draw();
                          return true;
                        },
                        out});
  }

  for (auto& v : variants)  // warm-up: shader JIT, pools
    if (!v.run()) return false;
  glFinish();
  for (int r = 0; r < o.runs; ++r)
    for (auto& v : variants) {
      glFinish();
      const auto start = std::chrono::steady_clock::now();
      if (!v.run()) return false;
      glFinish();
      v.ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double ssaoMs = median(variants[1].ms);
  const gpu::Texture2D* referenceOut = o.oldShaders ? variants.back().out : passOut;
  const double referenceMs = median(o.oldShaders ? variants.back().ms : variants[0].ms);
  const std::vector<float> referenceValues = referenceOut->readFloats();
  std::printf("%s %dx%d, %d runs, median fenced wall time; diff against the %s\n", in->name.c_str(),
              size.x, size.y, o.runs, o.oldShaders ? "old fragment blur" : "blur pass");
  for (const Variant& v : variants) {
    const double ms = median(v.ms);
    std::printf("  %-26s %8.2f ms", v.name.c_str(), ms);
    if (v.out) {
      const std::vector<float> values = v.out->readFloats();
      double maxDiff = 0.0;
      long differ = 0;
      for (std::size_t i = 0; i < values.size(); ++i) {
        const double d = std::abs(static_cast<double>(values[i]) - referenceValues[i]);
        maxDiff = std::max(maxDiff, d);
        differ += d != 0.0;
      }
      std::printf("  %5.1f %% of SSAO  ref/this %.2f  max |diff| %.3g (%ld px differ)",
                  100.0 * ms / ssaoMs, referenceMs / ms, maxDiff, differ);
    }
    std::printf("\n");
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    int w = 0, h = 0, gw = 0, gh = 0;
    if (arg.rfind("--runs=", 0) == 0) {
      o.runs = std::max(1, std::atoi(arg.c_str() + 7));
    } else if (std::sscanf(arg.c_str(), "--size=%dx%d", &w, &h) == 2 && w > 0 && h > 0) {
      o.size = {w, h};
    } else if (arg.rfind("--scene=", 0) == 0) {
      o.scenes.push_back(arg.substr(8));
    } else if (std::sscanf(arg.c_str(), "--variant=%dx%d/%dx%d", &w, &h, &gw, &gh) == 4 && w > 0 &&
               h > 0 && gw > 0 && gh > 0) {
      o.variants.push_back({{w, h}, {gw, gh}});
    } else if (arg.rfind("--old-shaders=", 0) == 0) {
      o.oldShaders = arg.substr(14);
    } else {
      std::fprintf(stderr,
                   "usage: blur_cost [--size=WxH] [--runs=N] [--scene=FILE]... "
                   "[--variant=BWxBH/GWxGH]... [--old-shaders=DIR]\n");
      return 2;
    }
  }
  if (o.scenes.empty()) o.scenes = {"cathedral.json", "dragon_box.json"};
  auto context = gpu::createHeadlessContext({.debugContext = false});
  if (!context) {
    std::fprintf(stderr, "%s\n", context.error().message.c_str());
    return 1;
  }
  gpu::ShaderLibrary shaders;
  graph::Executor executor((*context)->info());
  for (const std::string& scene : o.scenes)
    if (!measureScene(o, scene, shaders, executor)) return 1;
  return 0;
}
