// The G-buffer of hand-made scenes read back and held to analytic values:
// a plane at known depth and tilt gives depth = near / t (t the ray distance
// along −z) and its normal in every pixel, at scene scales from 1e-3 to 1e4.
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/graph/executor.hpp"
#include "engine/reference/lighting.hpp"
#include "engine/reference/octahedral.hpp"
#include "engine/scene/camera.hpp"
#include "tests/gpu/passes_deferred/deferred_test_scene.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

constexpr int width = 96, height = 64;
constexpr double fovRad = std::numbers::pi / 3.0;

struct GBufferReadBack {
  std::vector<float> depth, normals;
  std::vector<std::uint8_t> albedo, specular;
};

std::vector<std::uint8_t> bytesOf(const gpu::Texture2D& texture) {
  const auto bytes = texture.readBytes();
  return {reinterpret_cast<const std::uint8_t*>(bytes.data()),
          reinterpret_cast<const std::uint8_t*>(bytes.data()) + bytes.size()};
}

GBufferReadBack renderGBuffer(test::TestScene& scene, gpu::ShaderLibrary& shaders,
                              graph::Executor& executor, GBufferSettings settings = {},
                              bool useTextures = true) {
  graph::RenderGraph graph({width, height});
  auto out = addGBufferPass(graph, shaders, scene.gbufferInputs(useTextures), settings);
  EXPECT_TRUE(out) << out.error().message;
  if (!out) return {};
  for (auto t : {out->depth, out->normals, out->albedo, out->specular}) graph.markOutput(t);
  EXPECT_TRUE(graph.compile(executor.limits()));
  EXPECT_TRUE(graph.execute(executor));
  return {graph.outputTexture(out->depth).readFloats(),
          graph.outputTexture(out->normals).readFloats(), bytesOf(graph.outputTexture(out->albedo)),
          bytesOf(graph.outputTexture(out->specular))};
}

class GBufferPlane : public ::testing::TestWithParam<double> {};

// A plane through (0, 0, −2s) tilted 30° (normal (0, sin 30°, cos 30°)),
// scene scale s, near plane 0.05·s: depth and normal in every pixel.
TEST_P(GBufferPlane, DepthAndNormalsMatchTheAnalyticPlane) {
  const double s = GetParam();
  test::TestScene scene;
  const float near = static_cast<float>(0.05 * s);
  scene.projection =
      scene::reversedZInfinitePerspective(static_cast<float>(fovRad), float(width) / height, near);
  const double tilt = std::numbers::pi / 6.0;
  const auto rotation = glm::angleAxis(static_cast<float>(-tilt), glm::vec3(1, 0, 0));
  scene.add(scene.assets.add(test::makeQuad(40.0f)), scene.addMaterial(glm::vec3(0.5f)),
            glm::vec3(0, 0, -2.0 * s), rotation, glm::vec3(static_cast<float>(s)));
  scene.update();
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  const GBufferReadBack g = renderGBuffer(scene, shaders, executor);
  ASSERT_EQ(g.depth.size(), std::size_t{width} * height);

  const glm::dvec3 normal(0.0, std::sin(tilt), std::cos(tilt));
  const glm::dvec3 pointOnPlane(0.0, 0.0, -2.0 * s);
  double maxDepthError = 0.0, maxAngleDeg = 0.0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = std::size_t(y) * width + x;
      const glm::dvec3 ray = test::viewRay(x, y, width, height, fovRad);
      const double t = glm::dot(normal, pointOnPlane) / glm::dot(normal, ray);  // −z of the hit
      const double expected = near / t;
      maxDepthError = std::max(maxDepthError, std::abs(g.depth[i] - expected) / expected);
      const glm::dvec3 decoded(
          reference::octahedralDecode({g.normals[2 * i], g.normals[2 * i + 1]}));
      maxAngleDeg = std::max(maxAngleDeg, test::angleDeg(decoded, normal));
    }
  std::printf("scale %g: max relative depth error %.3g, max normal error %.4f deg\n", s,
              maxDepthError, maxAngleDeg);
  // Measured (3 runs alike) at most 5.1e-7 relative depth error (float
  // depth interpolation) and 0.0063° normal error at every scale. Bounds:
  // 4x the depth error; for normals one RG16F step of the octahedral code
  // (2^-11 near ±1, about 2^-11 rad = 0.028°), 0.03° (was 1e-5 and 0.1°).
  EXPECT_LT(maxDepthError, 2e-6);
  EXPECT_LT(maxAngleDeg, 0.03);
}

INSTANTIATE_TEST_SUITE_P(Scales, GBufferPlane, ::testing::Values(1.0, 1e-3, 1e4));

TEST(GBuffer, PlaneAtMinusTwoHasDepthNearOverTwoEverywhere) {
  test::TestScene scene;
  const float near = 0.05f;
  scene.projection =
      scene::reversedZInfinitePerspective(static_cast<float>(fovRad), float(width) / height, near);
  scene.add(scene.assets.add(test::makeQuad(20.0f)),
            scene.addMaterial(glm::vec3(0.5f, 0.25f, 1.0f), glm::vec3(0.04f, 0.5f, 1.0f), 64.0f),
            glm::vec3(0, 0, -2));
  scene.update();
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  const GBufferReadBack g = renderGBuffer(scene, shaders, executor);
  ASSERT_FALSE(g.depth.empty());
  for (std::size_t i = 0; i < g.depth.size(); ++i) {
    ASSERT_NEAR(g.depth[i], near / 2.0f, 1e-7f) << "pixel " << i;
    const glm::dvec3 n(reference::octahedralDecode({g.normals[2 * i], g.normals[2 * i + 1]}));
    ASSERT_LT(test::angleDeg(n, {0, 0, 1}), 0.1);
  }
  // Albedo and specular colour are sRGB-encoded; decoding gives the material back
  // within one 8-bit step. Shininess: log2(64)/11 = 0.545 → 139.
  const auto& a = g.albedo;
  EXPECT_NEAR(reference::srgbByteToLinear(a[0]), 0.5, 0.005);
  EXPECT_NEAR(reference::srgbByteToLinear(a[1]), 0.25, 0.005);
  EXPECT_EQ(a[2], 255);
  EXPECT_EQ(a[3], 255) << "geometry drawn";
  EXPECT_NEAR(reference::srgbByteToLinear(g.specular[0]), 0.04, 0.001);
  EXPECT_NEAR(reference::srgbByteToLinear(g.specular[1]), 0.5, 0.005);
  EXPECT_EQ(g.specular[3], 139);
}

TEST(GBuffer, SkyIsDepthZeroAndCulledMeshesAreNotDrawn) {
  test::TestScene scene;
  scene.projection =
      scene::reversedZInfinitePerspective(static_cast<float>(fovRad), float(width) / height, 0.05f);
  const auto quad = scene.assets.add(test::makeQuad(1.0f));
  const auto material = scene.addMaterial(glm::vec3(1.0f));
  scene.add(quad, material, glm::vec3(0, 0, 3));    // behind the camera
  scene.add(quad, material, glm::vec3(50, 0, -5));  // beside the view
  scene.update();
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  graph::RenderGraph graph({width, height});
  auto out = addGBufferPass(graph, shaders, scene.gbufferInputs());
  ASSERT_TRUE(out);
  EXPECT_EQ(out->drawCount, 0u);
  EXPECT_EQ(out->culledCount, 2u);
  EXPECT_EQ(scene.gpu.meshes.uploadCount(), 0u) << "culled meshes are not uploaded";
  EXPECT_TRUE(shaders.compiledVariants().empty()) << "no draw: no variant compiled";
  graph.markOutput(out->depth);
  graph.markOutput(out->albedo);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  for (float d : graph.outputTexture(out->depth).readFloats()) ASSERT_EQ(d, 0.0f);
  const auto albedo = bytesOf(graph.outputTexture(out->albedo));
  for (std::size_t i = 3; i < albedo.size(); i += 4) ASSERT_EQ(albedo[i], 0) << "sky alpha";
}

TEST(GBuffer, TexturedVariantOnlyWhenASceneUsesTextures) {
  test::TestScene scene;
  scene.projection =
      scene::reversedZInfinitePerspective(static_cast<float>(fovRad), float(width) / height, 0.05f);
  // A 64×64 texture in four 32×32 quadrants: memory rows 0…31 red | green,
  // rows 32…63 blue | white. GL puts memory row 0 at v = 0, which makeQuad
  // has at the bottom: red lands bottom-left, white top-right.
  scene::TextureData texels{"quadrants", 64, 64, std::vector<std::uint8_t>(64 * 64 * 4), true};
  for (int row = 0; row < 64; ++row)
    for (int column = 0; column < 64; ++column) {
      const int quadrant = (row >= 32 ? 2 : 0) + (column >= 32 ? 1 : 0);
      const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {255, 255, 255}};
      std::uint8_t* texel = &texels.rgba8[(std::size_t(row) * 64 + column) * 4];
      for (int c = 0; c < 3; ++c) texel[c] = colours[quadrant][c];
      texel[3] = 255;
    }
  scene::Material material;
  material.name = "quadrants";
  material.diffuseColor = glm::vec3(1.0f);
  material.diffuseTexture = scene.assets.add(texels);
  // 2 m wide at 2 m: about 55 × 55 pixels, so the texture is sampled near mip level 0.
  const auto quad = scene.assets.add(test::makeQuad(2.0f));
  scene.add(quad, scene.assets.add(material), glm::vec3(0, 0, -2));
  scene.update();

  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  const GBufferReadBack textured = renderGBuffer(scene, shaders, executor);
  EXPECT_EQ(shaders.compiledVariants(),
            std::vector<std::string>{gbufferShaderPrograms()[1].variantKey()});
  EXPECT_EQ(scene.gpu.textures.uploadCount(), 1u);
  ASSERT_FALSE(textured.albedo.empty());
  // Quadrant centres, e.g. view (−0.5, −0.5, −2) → pixel (34, 18).
  const struct {
    int x, y;
    std::uint8_t rgb[3];
  } expected[] = {{34, 18, {255, 0, 0}},
                  {61, 18, {0, 255, 0}},
                  {34, 45, {0, 0, 255}},
                  {61, 45, {255, 255, 255}}};
  for (const auto& e : expected) {
    const std::uint8_t* pixel = &textured.albedo[(std::size_t(e.y) * width + e.x) * 4];
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(pixel[c], e.rgb[c], 2) << "pixel (" << e.x << ", " << e.y << ") channel " << c;
  }
  EXPECT_EQ(textured.albedo[3], 0) << "corner pixel: sky beside the small quad";

  // Without textures (scene feature off) the same scene uses the plain variant only.
  gpu::ShaderLibrary plainShaders;
  renderGBuffer(scene, plainShaders, executor, {}, /*useTextures=*/false);
  EXPECT_EQ(plainShaders.compiledVariants(),
            std::vector<std::string>{gbufferShaderPrograms()[0].variantKey()});
  EXPECT_EQ(scene.gpu.meshes.uploadCount(), 1u) << "the quad was uploaded once for both frames";
}

TEST(GpuMeshRegistry, KeepsEachSceneAssetsMeshesApart) {
  // Handles index one SceneAssets, so scene two's mesh 0 is not scene one's
  // (the bench once drew the cathedral's meshes for the dragon box).
  scene::SceneAssets first, second;
  const auto quad = first.add(test::makeQuad(1.0f));
  const auto sphere = second.add(test::makeSphere(1.0f, 8, 16));
  ASSERT_EQ(quad.index, sphere.index);
  ASSERT_NE(first.mesh(quad).vertices.size(), second.mesh(sphere).vertices.size());
  render::GpuMeshRegistry registry;
  EXPECT_EQ(registry.get(quad, first).vertexCount(), first.mesh(quad).vertices.size());
  EXPECT_FALSE(registry.isUploaded(sphere, second));
  EXPECT_EQ(registry.get(sphere, second).vertexCount(), second.mesh(sphere).vertices.size());
  EXPECT_EQ(&registry.get(quad, first), &registry.get(quad, first)) << "uploaded once";
  EXPECT_EQ(registry.uploadCount(), 2u);
  const scene::SceneAssets copy = first;  // same handles, same data: shares the uploads
  EXPECT_TRUE(registry.isUploaded(quad, copy));
}

TEST(GBuffer, ZeroLengthNormalsAndBackFacesGiveFiniteFacingNormals) {
  test::TestScene scene;
  scene.projection =
      scene::reversedZInfinitePerspective(static_cast<float>(fovRad), float(width) / height, 0.05f);
  scene::MeshData broken = test::makeQuad(20.0f);
  for (auto& v : broken.vertices) v.normal = glm::vec3(0.0f);
  // Seen from behind: the quad is turned away from the camera.
  const auto away = glm::angleAxis(std::numbers::pi_v<float>, glm::vec3(0, 1, 0));
  scene.add(scene.assets.add(broken), scene.addMaterial(glm::vec3(0.5f)), glm::vec3(0, 0, -2),
            away);
  scene.update();
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  const GBufferReadBack culled = renderGBuffer(scene, shaders, executor);
  for (float d : culled.depth) ASSERT_EQ(d, 0.0f) << "back faces culled by default";

  const GBufferReadBack twoSided =
      renderGBuffer(scene, shaders, executor, {.cullBackFaces = false});
  ASSERT_FALSE(twoSided.depth.empty());
  double maxAngle = 0.0;
  for (std::size_t i = 0; i < twoSided.depth.size(); ++i) {
    ASSERT_TRUE(std::isfinite(twoSided.normals[2 * i]) &&
                std::isfinite(twoSided.normals[2 * i + 1]));
    ASSERT_NEAR(twoSided.depth[i], 0.025f, 1e-7f);
    const glm::dvec3 n(
        reference::octahedralDecode({twoSided.normals[2 * i], twoSided.normals[2 * i + 1]}));
    maxAngle = std::max(maxAngle, test::angleDeg(n, {0, 0, 1}));
  }
  std::printf("face normal from derivatives: max error %.4f deg\n", maxAngle);
  EXPECT_LT(maxAngle, 0.1);
}

}  // namespace
}  // namespace fovea::passes
