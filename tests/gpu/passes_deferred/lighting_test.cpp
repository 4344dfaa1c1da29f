// The lighting pass against engine/reference/lighting.cpp on the same
// read-back G-buffer: a sphere on a tilted plane under two directional
// lights, 300 point lights (ranges from 0.5 to 4 m) and a spot light, with
// an AO texture imported into the graph, applied with an intensity
// (ambient · AO^k).
#include <cmath>
#include <cstdio>
#include <limits>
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

  Lit render(const LightingSettings& settings, bool withAo, float aoIntensity = 1.0f) {
    graph::RenderGraph graph({width, height});
    auto g = addGBufferPass(graph, shaders, scene.gbufferInputs());
    EXPECT_TRUE(g);
    graph::Texture aoHandle = withAo ? graph.importTexture("ao", *ao) : graph::Texture{};
    auto lit = addLightingPass(graph, shaders,
                               {g->depth, g->normals, g->albedo, g->specular, aoHandle,
                                scene.projection, lights, aoIntensity},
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
  // albedo), hence 6e-3: 1.5x the largest relative difference measured in
  // every case here (4.08e-3, 3 runs alike). Prints the largest
  // relative difference where the reference is above 0.05 and the largest
  // absolute one below.
  void expectMatchesReference(const Lit& lit, const LightingSettings& settings, const char* what,
                              double relative = 6e-3, double aoIntensity = 1.0) {
    const auto expected =
        reference::referenceLighting(lit.gbuffer, referenceParams(settings, aoIntensity));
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

  reference::ReferenceLightingParams referenceParams(const LightingSettings& settings,
                                                     double aoIntensity) const {
    auto params = test::referenceLightingParams(settings, lights, scene.projection);
    params.aoIntensity = aoIntensity;
    return params;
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

// Intensity 2 squares the AO on the ambient term: the GPU image matches the
// reference's, and what it takes away from the intensity-1 image is, pixel
// for pixel, ambient · albedo · (AO − AO²) as the reference says.
TEST_F(Lighting, AoIntensityIsAnExponentOnTheAmbientAo) {
  const LightingSettings settings;
  const Lit one = render(settings, true, 1.0f);
  const Lit two = render(settings, true, 2.0f);
  expectMatchesReference(two, settings, "AO^2 on ambient", 6e-3, 2.0);
  const auto want1 = reference::referenceLighting(one.gbuffer, referenceParams(settings, 1.0));
  const auto want2 = reference::referenceLighting(two.gbuffer, referenceParams(settings, 2.0));
  int failures = 0, darkened = 0;
  double largest = 0.0;
  for (std::size_t i = 0; i < want1.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const double want = double(want1[i][c]) - double(want2[i][c]);
      const double got = double(one.rgba[4 * i + c]) - double(two.rgba[4 * i + c]);
      ASSERT_GE(want, 0.0) << "AO <= 1: a larger exponent never brightens";
      darkened += want > 1e-3;
      largest = std::max(largest, want);
      // Each image to 6e-3 relative (RGBA16F, llvmpipe's sRGB decode), so their difference too.
      const double tolerance = 6e-3 * (std::abs(want1[i][c]) + std::abs(want2[i][c])) + 2e-4;
      if (std::abs(got - want) > tolerance && failures++ < 5)
        ADD_FAILURE() << "pixel " << i << " channel " << c << ": GPU darkened by " << got
                      << ", reference " << want;
    }
  std::printf("AO^2: %d channels darkened by more than 1e-3, at most %.4f\n", darkened, largest);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(darkened, width * height) << "the ambient term darkens where AO < 1";
}

// Intensity 1 is the AO as read (no pow): bit for bit the image lit without
// an intensity given, from the same program variant; intensity 0 is bit for
// bit the image without AO.
TEST_F(Lighting, AoIntensityOneIsTheAoAsReadAndZeroIsNoAo) {
  const LightingSettings settings;
  const Lit asBefore = render(settings, true);
  const Lit one = render(settings, true, 1.0f);
  EXPECT_EQ(asBefore.rgba, one.rgba);
  const auto variants = shaders.compiledVariants();
  const Lit none = render(settings, false);
  const Lit zero = render(settings, true, 0.0f);
  EXPECT_EQ(none.rgba, zero.rgba);
  EXPECT_NE(one.rgba, zero.rgba);
  // Intensities are a uniform: no variant of their own.
  for (const auto& key : variants) EXPECT_EQ(key.find("INTENSITY"), std::string::npos) << key;
}

TEST_F(Lighting, ANegativeOrNanAoIntensityIsAnError) {
  for (float bad :
       {-1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    graph::RenderGraph graph({8, 8});
    auto result =
        addLightingPass(graph, shaders, {{}, {}, {}, {}, {}, scene.projection, lights, bad});
    ASSERT_FALSE(result) << bad;
    EXPECT_NE(
        result.error().message.find("lighting: AO intensity: expected a finite exponent >= 0"),
        std::string::npos)
        << result.error().message;
  }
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
  // reconstructed position; measured 4.08e-3 relative, the sRGB decode's
  // as everywhere else, so the same bound (was 1e-2).
  expectMatchesReference(lit, settings, "light on the surface");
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
