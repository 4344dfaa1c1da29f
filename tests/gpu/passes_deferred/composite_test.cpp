// The composite pass: each view against engine/reference/composite.cpp on
// the read-back input, and what the graph culls for each view of the whole
// deferred frame (addDeferredFrame with SSAO + blur).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/graph/executor.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/reference/composite.hpp"
#include "engine/reference/lighting.hpp"
#include "engine/scene/camera.hpp"
#include "tests/gpu/passes_deferred/deferred_test_scene.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr int width = 80, height = 60;

class Composite : public ::testing::Test {
 protected:
  void SetUp() override {
    scene.projection = scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 3.0f,
                                                           float(width) / height, 0.05f);
    const auto floor = scene.assets.add(test::makeQuad(30.0f));
    const auto sphere = scene.assets.add(test::makeSphere(1.0f, 16, 32));
    scene.add(floor, scene.addMaterial({0.6f, 0.55f, 0.5f}), {0, -1, -5},
              glm::angleAxis(-1.3f, glm::vec3(1, 0, 0)));
    scene.add(sphere, scene.addMaterial({0.9f, 0.3f, 0.1f}, glm::vec3(0.5f), 64.0f), {0, 0, -4});
    scene.update();
    // A bright light so the tone map's upper range is exercised too.
    lights.directional = {{glm::normalize(glm::vec3(0.2f, -1, -0.5f)), glm::vec3(6.0f)}};
    render::PointLight lamp;
    lamp.positionView = {1, 1, -3};
    lamp.rangeM = 4;
    lamp.radiance = glm::vec3(3);
    lights.points = {lamp};
  }

  struct Frame {
    std::unique_ptr<graph::RenderGraph> graph;
    DeferredFrameOutputs out;
  };

  Frame build(CompositeView view, AoMode ao) {
    Frame frame{std::make_unique<graph::RenderGraph>(glm::ivec2(width, height)), {}};
    DeferredFrameSettings settings;
    settings.ao.mode = ao;
    settings.ao.radiusM = 0.5f;
    settings.composite.view = view;
    settings.composite.exposure = 0.7f;
    auto out = addDeferredFrame(*frame.graph, shaders, scene.gbufferInputs(), lights, settings);
    EXPECT_TRUE(out) << out.error().message;
    if (out) frame.out = *out;
    return frame;
  }

  // The passes of the last executed frame (fenced timing reports each one at once).
  std::vector<std::string> executedPasses() {
    std::vector<std::string> names;
    for (const auto& pass : executor.timings().passes) names.push_back(pass.name);
    return names;
  }

  test::TestScene scene;
  render::SceneLights lights;
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info(), gpu::TimingMode::fenced};
};

std::vector<std::uint8_t> bytesOf(const gpu::Texture2D& texture) {
  const auto b = texture.readBytes();
  return {reinterpret_cast<const std::uint8_t*>(b.data()),
          reinterpret_cast<const std::uint8_t*>(b.data()) + b.size()};
}

// Every view's bytes against the CPU encoding of the same read-back input,
// within one 8-bit step (GL and the CPU may round a value on a .5 boundary
// differently; exp, pow and the sRGB curve differ in the last float bits).
TEST_F(Composite, EveryViewMatchesTheCpuReferenceWithinOneStep) {
  for (CompositeView view : allCompositeViews) {
    Frame frame = build(view, AoMode::full);
    auto& g = *frame.graph;
    const DeferredFrameOutputs& o = frame.out;
    g.markOutput(o.display);
    // Keep the composite's input alive for read-back.
    graph::Texture input = o.lit;
    if (view == CompositeView::ao) input = o.ao;
    if (view == CompositeView::aoRaw) input = o.aoRaw;
    if (view == CompositeView::normals) input = o.gbuffer.normals;
    if (view == CompositeView::depth) input = o.gbuffer.depth;
    if (view == CompositeView::albedo) input = o.gbuffer.albedo;
    g.markOutput(input);
    ASSERT_TRUE(g.compile(executor.limits()));
    ASSERT_TRUE(g.execute(executor));
    const auto display = bytesOf(g.outputTexture(o.display));
    const gpu::Texture2D& source = g.outputTexture(input);
    const bool bytes = view == CompositeView::albedo;
    const auto floats = bytes ? std::vector<float>{} : source.readFloats();
    const auto albedo = bytes ? bytesOf(source) : std::vector<std::uint8_t>{};
    const int channels = gpu::formatInfo(source.format()).channels;

    int worst = 0;
    for (int i = 0; i < width * height; ++i) {
      glm::dvec3 want(0.0);
      const float* f = floats.empty() ? nullptr : &floats[std::size_t(i) * channels];
      switch (view) {
        case CompositeView::final: want = reference::compositeFinal({f[0], f[1], f[2]}, 0.7); break;
        case CompositeView::ao:
        case CompositeView::aoRaw: want = glm::dvec3(reference::compositeAo(f[0])); break;
        case CompositeView::normals: want = reference::compositeNormal({f[0], f[1]}); break;
        case CompositeView::depth:
          want = glm::dvec3(reference::compositeDepth(f[0], 0.05, 10.0));
          break;
        case CompositeView::albedo:
          for (int c = 0; c < 3; ++c)
            want[c] =
                reference::referenceLinearToSrgb(reference::srgbByteToLinear(albedo[4 * i + c]));
          break;
      }
      for (int c = 0; c < 3; ++c) {
        const int difference =
            std::abs(int(display[4 * i + c]) - int(reference::toUnorm8(want[c])));
        worst = std::max(worst, difference);
      }
      ASSERT_EQ(display[4 * i + 3], 255);
    }
    std::printf("view %-8s max difference %d/255\n", compositeViewName(view), worst);
    EXPECT_LE(worst, 1) << compositeViewName(view);
  }
}

TEST_F(Composite, NormalsViewCullsAoAndLighting) {
  Frame frame = build(CompositeView::normals, AoMode::full);
  frame.graph->markOutput(frame.out.display);
  ASSERT_TRUE(frame.graph->compile(executor.limits()));
  std::vector<std::string> culled;
  for (const auto& c : frame.graph->compiled().culled) culled.push_back(c.name);
  std::sort(culled.begin(), culled.end());
  // Lighting (and its light culling) is not even added: only the final view reads it.
  EXPECT_EQ(culled,
            (std::vector<std::string>{"ao blur", "ao input",
                                      passes::aoEstimatorPassName(ao::defaultAoEstimator)}));
  const auto created = gpu::textureStats().created;
  ASSERT_TRUE(frame.graph->execute(executor));
  EXPECT_EQ(executedPasses(), (std::vector<std::string>{"gbuffer", "composite"}));
  // Depth and normals (the G-buffer writes no material for this view) and
  // the display; no AO or lit texture.
  EXPECT_EQ(gpu::textureStats().created - created, 3u);
  std::printf("%s", frame.graph->dump().c_str());
}

TEST_F(Composite, AoOffRunsNoAoPassAndAllocatesNoAoTexture) {
  Frame frame = build(CompositeView::final, AoMode::off);
  frame.graph->markOutput(frame.out.display);
  ASSERT_TRUE(frame.graph->compile(executor.limits()));
  EXPECT_TRUE(frame.graph->compiled().culled.empty()) << "nothing to cull: no AO pass was added";
  for (const auto& t : frame.graph->compiled().transients)
    EXPECT_EQ(t.name.find("ao"), std::string::npos) << t.name;
  ASSERT_TRUE(frame.graph->execute(executor));
  EXPECT_EQ(executedPasses(),
            (std::vector<std::string>{"gbuffer", "light culling", "lighting", "composite"}));
  for (const auto& key : shaders.compiledVariants()) {
    EXPECT_EQ(key.find("ssao"), std::string::npos) << key;
    EXPECT_EQ(key.find("|AO"), std::string::npos) << key;
  }
}

TEST_F(Composite, AoViewsWithAoOffAreAClearError) {
  graph::RenderGraph graph({width, height});
  DeferredFrameSettings settings;
  settings.composite.view = CompositeView::aoRaw;
  auto out = addDeferredFrame(graph, shaders, scene.gbufferInputs(), lights, settings);
  ASSERT_FALSE(out);
  EXPECT_NE(out.error().message.find("view 'ao-raw' needs"), std::string::npos)
      << out.error().message;
}

TEST_F(Composite, FinalImageHasNoNanAndSkyIsBlack) {
  Frame frame = build(CompositeView::final, AoMode::full);
  frame.graph->markOutput(frame.out.display);
  frame.graph->markOutput(frame.out.lit);
  frame.graph->markOutput(frame.out.ao);
  ASSERT_TRUE(frame.graph->compile(executor.limits()));
  ASSERT_TRUE(frame.graph->execute(executor));
  for (float v : frame.graph->outputTexture(frame.out.lit).readFloats())
    ASSERT_TRUE(std::isfinite(v));
  for (float v : frame.graph->outputTexture(frame.out.ao).readFloats())
    ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << v;
  const auto display = bytesOf(frame.graph->outputTexture(frame.out.display));
  // Top-left corner looks over the tilted floor into the sky.
  const std::uint8_t* corner = &display[(std::size_t(height - 1) * width) * 4];
  EXPECT_EQ(corner[0] + corner[1] + corner[2], 0);
}

}  // namespace
}  // namespace fovea::passes
