#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

#include "engine/passes/ao_input.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/gpu/texture.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::test {

const gpu::ContextInfo& SsaoHarness::glContextInfo() { return glContext().info(); }

AoImages SsaoHarness::run(const SyntheticGBuffer& g, const passes::SsaoSettings& settings,
                          const passes::BilateralBlurSettings& blurSettings,
                          const std::vector<float>* rawOverride) {
  return runChain(
      g,
      [&](graph::RenderGraph& graph, graph::Texture aoInput) -> core::Result<graph::Texture> {
        auto ssao = passes::addSsaoPass(graph, shaders_, {aoInput, g.projection}, settings);
        if (!ssao) return std::unexpected(ssao.error());
        return ssao->ao;
      },
      blurSettings, rawOverride);
}

std::vector<float> SsaoHarness::runGtao(const SyntheticGBuffer& g,
                                        const passes::GtaoSettings& settings) {
  return runChain(
             g,
             [&](graph::RenderGraph& graph,
                 graph::Texture aoInput) -> core::Result<graph::Texture> {
               auto gtao = passes::addGtaoPass(graph, shaders_, {aoInput, g.projection}, settings);
               if (!gtao) return std::unexpected(gtao.error());
               return gtao->ao;
             },
             {}, nullptr)
      .raw;
}

AoImages SsaoHarness::runChain(const SyntheticGBuffer& g, const AddEstimator& addEstimator,
                               const passes::BilateralBlurSettings& blurSettings,
                               const std::vector<float>* rawOverride) {
  auto gbuffer = uploadGBuffer(g);
  auto raw = gpu::Texture2D::create("test raw ao", {g.size.x, g.size.y, gpu::TextureFormat::r16f});
  if (!gbuffer || !raw) {
    ADD_FAILURE() << "cannot create the G-buffer textures";
    return {};
  }
  if (rawOverride) raw->upload(std::as_bytes(std::span(*rawOverride)));

  graph::RenderGraph graph(g.size);
  const graph::Texture depthHandle = graph.importTexture("depth", gbuffer->depth);
  const graph::Texture normalHandle = graph.importTexture("normals", gbuffer->normals);
  auto aoInput = passes::addAoInputPass(graph, shaders_, {depthHandle, normalHandle, g.projection});
  if (!aoInput) {
    ADD_FAILURE() << aoInput.error().message;
    return {};
  }
  graph::Texture rawHandle;
  if (rawOverride) {
    rawHandle = graph.importTexture("raw ao", *raw);
  } else {
    auto estimated = addEstimator(graph, *aoInput);
    if (!estimated) {
      ADD_FAILURE() << estimated.error().message;
      return {};
    }
    rawHandle = *estimated;
    graph.markOutput(rawHandle);
  }
  auto blurred = passes::addBilateralBlurPass(graph, shaders_, {rawHandle, *aoInput, g.projection},
                                              blurSettings);
  if (!blurred) {
    ADD_FAILURE() << blurred.error().message;
    return {};
  }
  graph.markOutput(blurred->ao);
  if (auto ok = graph.compile(executor_.limits()); !ok) {
    ADD_FAILURE() << ok.error().message;
    return {};
  }
  if (auto ok = graph.execute(executor_); !ok) {
    ADD_FAILURE() << ok.error().message;
    return {};
  }
  AoImages images;
  images.raw = rawOverride ? *rawOverride : graph.outputTexture(rawHandle).readFloats();
  images.blurred = graph.outputTexture(blurred->ao).readFloats();
  return images;
}

std::optional<GBufferTextures> uploadGBuffer(const SyntheticGBuffer& g) {
  auto depth =
      gpu::Texture2D::create("test depth", {g.size.x, g.size.y, gpu::TextureFormat::depth32f});
  auto normals =
      gpu::Texture2D::create("test normals", {g.size.x, g.size.y, gpu::TextureFormat::rg16f});
  if (!depth || !normals) {
    ADD_FAILURE() << "cannot create the G-buffer textures: "
                  << (depth ? normals.error().message : depth.error().message);
    return std::nullopt;
  }
  depth->upload(std::as_bytes(std::span(g.depth)));
  normals->upload(std::as_bytes(std::span(g.encodedNormals)));
  return GBufferTextures{std::move(*depth), std::move(*normals)};
}

reference::GBufferView view(const SyntheticGBuffer& g) { return {g.size, g.depth, g.normals}; }

reference::SsaoReferenceSettings referenceSettings(const passes::SsaoSettings& s) {
  reference::SsaoReferenceSettings r{s.radiusM, s.biasM, s.biasDepthFactor, s.sampleCount, {}};
  r.frameIndex = s.frameIndex;
  return r;
}

std::vector<double> cpuSsao(const SyntheticGBuffer& g, const passes::SsaoSettings& s) {
  auto kernel = ao::ssaoKernel(s.kernelSize);
  if (!kernel) {
    ADD_FAILURE() << kernel.error().message;
    return {};
  }
  auto ao = reference::ssaoReference(view(g), g.projection, *kernel, ao::ssaoRotationNoise(),
                                     referenceSettings(s));
  if (!ao) {
    ADD_FAILURE() << ao.error().message;
    return {};
  }
  return *ao;
}

Difference compare(const std::vector<float>& gpu, const std::vector<double>& cpu) {
  Difference d;
  if (gpu.size() != cpu.size() || gpu.empty()) {
    ADD_FAILURE() << "sizes differ: " << gpu.size() << " vs " << cpu.size();
    return d;
  }
  std::size_t over = 0;
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    const double diff = std::abs(static_cast<double>(gpu[i]) - cpu[i]);
    d.maxAbs = std::max(d.maxAbs, std::isfinite(diff) ? diff : 1e9);
    d.mean += diff;
    over += diff > 1.0 / 255.0;
  }
  d.mean /= static_cast<double>(gpu.size());
  d.shareOver1Of255 = static_cast<double>(over) / static_cast<double>(gpu.size());
  return d;
}

std::vector<double> toDouble(const std::vector<float>& v) { return {v.begin(), v.end()}; }

}  // namespace fovea::test
