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
#include "engine/reference/auto_exposure.hpp"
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

  Frame build(CompositeView view, AoMode ao, std::optional<float> exposure = 0.7f) {
    Frame frame{std::make_unique<graph::RenderGraph>(glm::ivec2(width, height)), {}};
    DeferredFrameSettings settings;
    settings.ao.mode = ao;
    settings.ao.radiusM = 0.5f;
    settings.composite.view = view;
    settings.composite.exposure = exposure;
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
    // Measured 0 in every view; one 8-bit step allows float-vs-double
    // rounding at a byte boundary.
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

// Automatic exposure: the pass's texel against the CPU twin on the read-back
// lit image, then the display against the reference encoding at that
// exposure. The GPU sums 4096 float logs in a tree of 12 halvings where the
// CPU sums doubles: each level rounds once (2^-24 relative), so the mean log
// is off by up to 12·6e-8 = 7e-7 of its size, and the exposure, its exp, by
// as much relative per unit of log. Measured 1.6e-7 (3 runs alike); the
// tolerance 1e-6, 6x that (was 2e-5); a wrong grid or row order moves it by
// > 1e-2.
TEST_F(Composite, AutomaticExposureMatchesTheCpuTwin) {
  Frame frame = build(CompositeView::final, AoMode::full, std::nullopt);
  auto& g = *frame.graph;
  ASSERT_TRUE(frame.out.exposure.valid());
  g.markOutput(frame.out.display);
  g.markOutput(frame.out.lit);
  g.markOutput(frame.out.exposure);
  ASSERT_TRUE(g.compile(executor.limits()));
  ASSERT_TRUE(g.execute(executor));
  const float gpuExposure = g.outputTexture(frame.out.exposure).readFloats()[0];
  const auto lit = g.outputTexture(frame.out.lit).readFloats(gpu::RowOrder::topFirst);
  std::vector<glm::vec3> rgb(lit.size() / 4);
  for (std::size_t i = 0; i < rgb.size(); ++i)
    rgb[i] = {lit[4 * i], lit[4 * i + 1], lit[4 * i + 2]};
  auto want = reference::autoExposure(rgb, {width, height});
  ASSERT_TRUE(want) << want.error().message;
  std::printf("automatic exposure: GPU %.7g, CPU %.7g, relative difference %.2g\n", gpuExposure,
              *want, std::abs(gpuExposure / *want - 1.0));
  EXPECT_NEAR(gpuExposure / *want, 1.0, 1e-6);
  EXPECT_GT(*want, 0.1);  // the scene is not black: the clamp did not decide it
  EXPECT_LT(*want, 10.0);

  const auto display = bytesOf(g.outputTexture(frame.out.display));
  const auto bottomFirst = g.outputTexture(frame.out.lit).readFloats();
  int worst = 0;
  for (int i = 0; i < width * height; ++i) {
    const float* f = &bottomFirst[std::size_t(i) * 4];
    const glm::dvec3 encoded = reference::compositeFinal({f[0], f[1], f[2]}, gpuExposure);
    for (int c = 0; c < 3; ++c)
      worst =
          std::max(worst, std::abs(int(display[4 * i + c]) - int(reference::toUnorm8(encoded[c]))));
  }
  EXPECT_LE(worst, 1);
}

// Stiff cases of the automatic exposure: a frame of black sky (the
// log-average is δ, the exposure key/δ = 1800) and a frame of blinding light
// (the lighting pass's 65000 clamp) both end at the clamp, not at infinity
// or 0, and the display stays finite: black stays black, white stays white.
TEST_F(Composite, AutomaticExposureClampsBlackAndBlindingFrames) {
  struct Case {
    const char* name;
    float sun;
    float wantExposure;
  };
  for (const Case c : {Case{"black", 0.0f, 64.0f}, Case{"blinding", 1e9f, 1.0f / 64.0f}}) {
    lights.directional = {{glm::normalize(glm::vec3(0.2f, -1, -0.5f)), glm::vec3(c.sun)}};
    lights.points.clear();
    Frame frame{std::make_unique<graph::RenderGraph>(glm::ivec2(width, height)), {}};
    DeferredFrameSettings settings;
    settings.lighting.ambient = glm::vec3(c.sun);
    settings.lighting.skyColor = glm::vec3(std::min(c.sun, 6e4f));  // the sky blinds too
    auto out = addDeferredFrame(*frame.graph, shaders, scene.gbufferInputs(), lights, settings);
    ASSERT_TRUE(out) << out.error().message;
    frame.graph->markOutput(out->exposure);
    frame.graph->markOutput(out->display);
    ASSERT_TRUE(frame.graph->compile(executor.limits()));
    ASSERT_TRUE(frame.graph->execute(executor));
    EXPECT_EQ(frame.graph->outputTexture(out->exposure).readFloats()[0], c.wantExposure) << c.name;
    const auto display = bytesOf(frame.graph->outputTexture(out->display));
    // The sphere's centre pixel: lit by the sun (or not at all).
    const std::size_t centre = (std::size_t(height / 2) * width + width / 2) * 4;
    EXPECT_EQ(int(display[centre]), c.sun > 0 ? 255 : 0) << c.name;
  }
}

// The tone map's shape, from its definition: black to black, the identity
// less the 0.04 offset in the linear part, monotone, white at infinity, and
// NaN / negative inputs to black.
TEST(ToneMapNeutral, FollowsItsDefinition) {
  using reference::referenceToneMap;
  EXPECT_EQ(referenceToneMap(glm::dvec3(0.0), 1.0), glm::dvec3(0.0));
  EXPECT_NEAR(referenceToneMap(glm::dvec3(0.5), 1.0).x, 0.46, 1e-12);
  EXPECT_NEAR(referenceToneMap(glm::dvec3(0.04), 1.0).x, 0.04 - (0.04 - 6.25 * 0.04 * 0.04), 1e-12);
  double previous = -1.0;
  for (double x = 0.0; x < 100.0; x += 0.01) {
    const double y = referenceToneMap(glm::dvec3(x), 1.0).x;
    EXPECT_GE(y, previous) << x;
    EXPECT_LT(y, 1.0) << x;
    previous = y;
  }
  EXPECT_NEAR(referenceToneMap(glm::dvec3(1e30), 1.0).x, 1.0, 1e-12);
  EXPECT_EQ(referenceToneMap(glm::dvec3(std::nan(""), -1.0, 0.0), 1.0), glm::dvec3(0.0));
  // Hue kept below the shoulder: the ratios of (r, g, b) − offset are the input's.
  const glm::dvec3 orange = referenceToneMap({0.6, 0.3, 0.1}, 1.0);
  EXPECT_NEAR((orange.x) / (orange.y), (0.6 - 0.04) / (0.3 - 0.04), 1e-12);
}

}  // namespace
}  // namespace fovea::passes
