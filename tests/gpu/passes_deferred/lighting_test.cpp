// The lighting pass against engine/reference/lighting.cpp on the same
// read-back G-buffer: a sphere on a tilted plane under two directional
// lights, 300 point lights (ranges from 0.5 to 4 m) and a spot light, with
// an AO texture imported into the graph.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "engine/graph/executor.hpp"
#include "engine/passes/lighting.hpp"
#include "engine/reference/lighting.hpp"
#include "engine/scene/camera.hpp"
#include "tests/gpu/passes_deferred/deferred_test_scene.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr int width = 96, height = 72;

struct Lit {
  std::vector<float> rgba;  // the GPU image
  reference::CpuGBuffer gbuffer;
};

class Lighting : public ::testing::Test {
 protected:
  void SetUp() override {
    scene.projection = scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 3.0f,
                                                           float(width) / height, 0.05f);
    scene.addFloorAndSphere();
    scene.update();

    // AO 0.2 … 1 in a pattern that differs from pixel to pixel.
    auto texture = gpu::Texture2D::create("test ao", {width, height, gpu::TextureFormat::r16f});
    ASSERT_TRUE(texture);
    std::vector<float> values(std::size_t{width} * height);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        values[std::size_t(y) * width + x] = 0.2f + 0.8f * float((x * 7 + y * 3) % 16) / 15.0f;
    texture->upload(std::as_bytes(std::span(values)));
    ao = std::make_unique<gpu::Texture2D>(std::move(*texture));

    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 300; ++i) {
      render::PointLight light;
      light.positionView = {-4.0f + 8.0f * unit(random), -1.5f + 4.0f * unit(random),
                            -2.0f - 6.0f * unit(random)};
      light.rangeM = 0.5f + 3.5f * unit(random);
      light.radiance = glm::vec3(unit(random), unit(random), unit(random)) * 0.3f;
      lights.points.push_back(light);
    }
    render::PointLight spot;
    spot.positionView = {0, 3, -4};
    spot.radiance = glm::vec3(8.0f);
    spot.spotDirectionView = glm::normalize(glm::vec3(0, -1, -0.3f));
    spot.cosInner = std::cos(0.3f);
    spot.cosOuter = std::cos(0.5f);
    lights.points.push_back(spot);
    lights.directional = {{glm::normalize(glm::vec3(0.3f, -1, -0.4f)), {1.0f, 0.95f, 0.9f}},
                          {glm::normalize(glm::vec3(-1, -0.2f, 0.1f)), {0.1f, 0.1f, 0.3f}}};
  }

  Lit render(const LightingSettings& settings, bool withAo) {
    graph::RenderGraph graph({width, height});
    auto g = addGBufferPass(graph, shaders, scene.gbufferInputs());
    EXPECT_TRUE(g);
    graph::Texture aoHandle = withAo ? graph.importTexture("ao", *ao) : graph::Texture{};
    auto lit = addLightingPass(
        graph, shaders,
        {g->depth, g->normals, g->albedo, g->specular, aoHandle, scene.projection, lights},
        settings);
    EXPECT_TRUE(lit) << lit.error().message;
    for (auto t : {g->depth, g->normals, g->albedo, g->specular, lit->lit}) graph.markOutput(t);
    EXPECT_TRUE(graph.compile(executor.limits()));
    EXPECT_TRUE(graph.execute(executor));
    Lit out;
    out.rgba = graph.outputTexture(lit->lit).readFloats();
    auto bytes = [&](graph::Texture t) {
      const auto b = graph.outputTexture(t).readBytes();
      return std::vector<std::uint8_t>(reinterpret_cast<const std::uint8_t*>(b.data()),
                                       reinterpret_cast<const std::uint8_t*>(b.data()) + b.size());
    };
    out.gbuffer = {width,
                   height,
                   graph.outputTexture(g->depth).readFloats(),
                   graph.outputTexture(g->normals).readFloats(),
                   bytes(g->albedo),
                   bytes(g->specular),
                   withAo ? ao->readFloats() : std::vector<float>{}};
    return out;
  }

  // |gpu − cpu| ≤ relative·|cpu| + 1e-4 per channel: RGBA16F keeps 11 bits
  // (relative step 4.9e-4) and the shader works in float; llvmpipe decodes
  // sRGB texels approximately (measured: +0.41% for byte 124, the sphere's
  // albedo), hence 6e-3. Prints the largest
  // relative difference where the reference is above 0.05 and the largest
  // absolute one below.
  void expectMatchesReference(const Lit& lit, const LightingSettings& settings, const char* what,
                              double relative = 6e-3) {
    const auto expected = reference::referenceLighting(
        lit.gbuffer, test::referenceLightingParams(settings, lights, scene.projection));
    double maxRelative = 0.0, maxAbsoluteDark = 0.0;
    int failures = 0, geometry = 0;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      if (lit.gbuffer.depth[i] > 0.0f) ++geometry;
      for (int c = 0; c < 3; ++c) {
        const double want = expected[i][c], got = lit.rgba[4 * i + c];
        ASSERT_TRUE(std::isfinite(got)) << "pixel " << i;
        const double error = std::abs(got - want);
        if (std::abs(want) > 0.05) {
          maxRelative = std::max(maxRelative, error / std::abs(want));
        } else
          maxAbsoluteDark = std::max(maxAbsoluteDark, error);
        if (error > relative * std::abs(want) + 1e-4 && failures++ < 5)
          ADD_FAILURE() << what << ": pixel " << i << " channel " << c << ": GPU " << got
                        << ", reference " << want;
      }
    }
    std::printf(
        "%s: max relative difference %.2e (values > 0.05), max absolute %.2e (below), %d "
        "geometry pixels\n",
        what, maxRelative, maxAbsoluteDark, geometry);
    EXPECT_EQ(failures, 0);
    EXPECT_GT(geometry, width * height / 2) << "the scene fills most of the image";
  }

  test::TestScene scene;
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
  std::unique_ptr<gpu::Texture2D> ao;
  render::SceneLights lights;
};

TEST_F(Lighting, AmbientOnlyAoMatchesTheCpuReference) {
  const LightingSettings settings;
  expectMatchesReference(render(settings, true), settings, "AO on ambient");
}

TEST_F(Lighting, AoOnAllTermsMatchesTheCpuReference) {
  LightingSettings settings;
  settings.aoOnAllTerms = true;
  expectMatchesReference(render(settings, true), settings, "AO on all terms");
}

TEST_F(Lighting, WithoutAoOrSpecularMatchesAndUsesTheSmallerVariant) {
  LightingSettings settings;
  settings.specular = false;
  settings.skyColor = {0.1f, 0.2f, 0.3f};
  expectMatchesReference(render(settings, false), settings, "no AO, no specular");
  const std::string used = lightingProgram({.pointLights = true,
                                            .tiledLights = true,
                                            .spotLights = true,  // the fixture has spot lights
                                            .lightBlock = true,
                                            .tileListTexture = true,
                                            .bottomTestedLoops = true})
                               .variantKey();
  const auto compiled = shaders.compiledVariants();
  EXPECT_NE(std::find(compiled.begin(), compiled.end(), used), compiled.end());
  for (const auto& key : compiled) EXPECT_EQ(key.find("|AO"), std::string::npos) << key;
}

TEST_F(Lighting, NoPointLightsCompilesWithoutThePointLightLoop) {
  lights.points.clear();
  const LightingSettings settings;
  expectMatchesReference(render(settings, true), settings, "directional only");
  for (const auto& key : shaders.compiledVariants())
    EXPECT_EQ(key.find("POINT_LIGHTS"), std::string::npos) << key;
}

TEST_F(Lighting, ALightInsideTheSurfaceStaysFinite) {
  // A light exactly at a surface point and one with range 0 (unlimited).
  lights.points.resize(2);
  lights.points[0] = {};
  lights.points[0].positionView = {0.3f, 0.0f, -4.0f};  // the sphere's front pole
  lights.points[0].radiance = glm::vec3(1e4f);
  lights.points[1] = {};
  lights.points[1].positionView = {0, 0, -1};
  const LightingSettings settings;
  const Lit lit = render(settings, true);
  for (float v : lit.rgba) ASSERT_TRUE(std::isfinite(v));
  // 1/d² next to the light magnifies the float-vs-double difference of the
  // reconstructed position (measured 0.4% at d ≈ 1 cm): 1% there.
  expectMatchesReference(lit, settings, "light on the surface", 1e-2);
}

TEST_F(Lighting, MoreDirectionalLightsThanSupportedIsAnError) {
  lights.directional.resize(maxDirectionalLights + 1);
  graph::RenderGraph graph({8, 8});
  auto result = addLightingPass(graph, shaders, {{}, {}, {}, {}, {}, scene.projection, lights});
  ASSERT_FALSE(result);
  EXPECT_NE(result.error().message.find("directional lights"), std::string::npos);
}

}  // namespace
}  // namespace fovea::passes
