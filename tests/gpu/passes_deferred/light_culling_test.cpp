// Tiled light culling (engine/passes/light_culling.hpp): lighting with the
// tile lists against unculled lighting (the CPU reference,
// engine/reference/lighting.cpp, and the pass's LightCulling::none loop) in
// the cathedral with every candle lit and on 256 mixed lights; the lists
// themselves on a synthetic depth plane, with the expected answers worked
// out here from the geometry; and what the graph leaves out of a frame (the
// cull pass with lighting, the G-buffer's material targets in an AO frame).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/passes/light_culling.hpp"
#include "engine/passes/lighting.hpp"
#include "engine/reference/lighting.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"
#include "tests/gpu/passes_deferred/deferred_test_scene.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

std::vector<std::uint8_t> bytesOf(const gpu::Texture2D& texture) {
  const auto b = texture.readBytes();
  const auto* p = reinterpret_cast<const std::uint8_t*>(b.data());
  return {p, p + b.size()};
}

std::vector<std::uint32_t> countsOf(const gpu::Texture2D& texture) {
  const auto b = texture.readBytes();
  std::vector<std::uint32_t> counts(b.size() / 4);
  std::memcpy(counts.data(), b.data(), counts.size() * 4);
  return counts;
}

struct Comparison {
  double maxCulledVsUnculled = 0.0;  // the two GPU loops
  double maxPathsVsBaseline = 0.0;   // culled, settings.paths against LightingPaths::baseline()
  double maxVsReference = 0.0;       // culled GPU against the CPU reference (absolute)
  double maxRelativeVsReference = 0.0;
  int geometry = 0;
  int overflowTiles = 0;
  double meanListed = 0.0;
};

// The G-buffer once, then lighting with the tile lists and without, and
// with the lists and the baseline data paths (the first tiled version), in one graph.
Comparison compareCulledWithUnculled(const GBufferInputs& gbufferInputs, glm::ivec2 size,
                                     const glm::mat4& projection, const render::SceneLights& lights,
                                     LightingSettings settings, gpu::ShaderLibrary& shaders,
                                     graph::Executor& executor, bool againstBaseline = true) {
  Comparison result;
  graph::RenderGraph graph(size);
  auto g = addGBufferPass(graph, shaders, gbufferInputs);
  EXPECT_TRUE(g) << g.error().message;
  const LightingInputs inputs{g->depth, g->normals, g->albedo, g->specular, {}, projection, lights};
  settings.lightCulling = LightCulling::tiled;
  auto culled = addLightingPass(graph, shaders, inputs, settings);
  EXPECT_TRUE(culled) << culled.error().message;
  LightingSettings baselineSettings = settings;
  baselineSettings.paths = LightingPaths::baseline();
  // (A third program to compile: only where the test asks for it.)
  auto baseline =
      againstBaseline ? addLightingPass(graph, shaders, inputs, baselineSettings) : culled;
  EXPECT_TRUE(baseline) << baseline.error().message;
  settings.lightCulling = LightCulling::none;
  auto unculled = addLightingPass(graph, shaders, inputs, settings);
  EXPECT_TRUE(unculled) << unculled.error().message;
  EXPECT_TRUE(culled->tiles.counts.valid());
  for (auto t : {g->depth, g->normals, g->albedo, g->specular, culled->lit, unculled->lit,
                 baseline->lit, culled->tiles.counts})
    graph.markOutput(t);
  EXPECT_TRUE(graph.compile(executor.limits()));
  EXPECT_TRUE(graph.execute(executor));

  const auto a = graph.outputTexture(culled->lit).readFloats();
  const auto b = graph.outputTexture(unculled->lit).readFloats();
  const auto old = graph.outputTexture(baseline->lit).readFloats();
  for (std::size_t i = 0; i < a.size(); ++i)
    result.maxPathsVsBaseline =
        std::max(result.maxPathsVsBaseline, double(std::abs(a[i] - old[i])));
  const reference::CpuGBuffer cpu{size.x,
                                  size.y,
                                  graph.outputTexture(g->depth).readFloats(),
                                  graph.outputTexture(g->normals).readFloats(),
                                  bytesOf(graph.outputTexture(g->albedo)),
                                  bytesOf(graph.outputTexture(g->specular)),
                                  {}};
  const auto expected = reference::referenceLighting(
      cpu, test::referenceLightingParams(settings, lights, projection));
  for (std::size_t i = 0; i < expected.size(); ++i) {
    result.geometry += cpu.depth[i] > 0.0f;
    for (int c = 0; c < 3; ++c) {
      const double got = a[4 * i + c];
      result.maxCulledVsUnculled =
          std::max(result.maxCulledVsUnculled, std::abs(got - b[4 * i + c]));
      const double error = std::abs(got - expected[i][c]);
      result.maxVsReference = std::max(result.maxVsReference, error);
      if (std::abs(expected[i][c]) > 0.05)
        result.maxRelativeVsReference =
            std::max(result.maxRelativeVsReference, error / std::abs(expected[i][c]));
      // lighting_test.cpp's bound: llvmpipe decodes sRGB texels approximately (0.41%).
      EXPECT_LE(error, 6e-3 * std::abs(expected[i][c]) + 1e-4) << "pixel " << i << " channel " << c;
      if (error > 6e-3 * std::abs(expected[i][c]) + 1e-4) return result;
    }
  }
  const auto counts = countsOf(graph.outputTexture(culled->tiles.counts));
  double sum = 0.0;
  int withLights = 0;
  for (std::uint32_t n : counts) {
    if (n == tileLightsOverflow) {
      ++result.overflowTiles;
      sum += double(lights.points.size());
      ++withLights;
    } else if (n > 0) {
      sum += n;
      ++withLights;
    }
  }
  result.meanListed = withLights ? sum / withLights : 0.0;
  return result;
}

void print(const char* what, const Comparison& c) {
  std::printf(
      "%s: culled vs unculled GPU max |diff| %.3g; vs the baseline data paths %.3g; culled vs "
      "CPU reference max |diff| %.3g (relative %.2e above 0.05); %d geometry pixels, %.1f "
      "lights per lit tile, %d tiles overflowed\n",
      what, c.maxCulledVsUnculled, c.maxPathsVsBaseline, c.maxVsReference, c.maxRelativeVsReference,
      c.geometry, c.meanListed, c.overflowTiles);
}

TEST(LightCulling, CathedralWithEveryCandleLitMatchesUnculledLighting) {
  // The .glb as loaded has every candle burning (the game's CathedralProps
  // puts them out and lights them one by one): 10 candles, 5 lamps.
  ecs::World world;
  scene::SceneAssets assets;
  auto imported =
      scene::importGltf(std::string(FOVEA_GENERATED_ASSETS_DIR) + "/cathedral.glb", world, assets);
  ASSERT_TRUE(imported) << imported.error().message;
  scene::updateWorldTransforms(world);
  scene::updateWorldBounds(world);
  const glm::ivec2 size(192, 108);
  // In the chancel, looking at the altar and its candles.
  const glm::mat4 view =
      glm::lookAt(glm::vec3(0.0f, 2.2f, -27.0f), glm::vec3(0.0f, 1.7f, -34.0f), glm::vec3(0, 1, 0));
  const glm::mat4 projection = scene::reversedZInfinitePerspective(
      std::numbers::pi_v<float> / 3.0f, float(size.x) / float(size.y), 0.05f);
  render::GpuSceneCache cache;
  auto lists = render::collectFrameLists(world, assets, cache, view, projection, false);
  ASSERT_TRUE(lists) << lists.error().message;
  ASSERT_GE(lists->lights.points.size(), 15u) << "10 candles and 5 lamps";
  lists->lights.directional = {
      {glm::normalize(glm::mat3(view) * glm::vec3(0.3f, -1.0f, -0.2f)), glm::vec3(2.0f)}};
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  const Comparison c = compareCulledWithUnculled({lists->draws, view, projection}, size, projection,
                                                 lists->lights, {}, shaders, executor);
  print("cathedral, every candle lit", c);
  // The culling is exact (docs/ARCHITECTURE.md): measured 0 here and in every
  // case below, so bit for bit (was 1/255).
  EXPECT_EQ(c.maxCulledVsUnculled, 0.0);
  EXPECT_EQ(c.maxPathsVsBaseline, 0.0) << "the data paths change how, not what, lighting computes";
  // Point lights only: the default paths compiled lighting without the cone
  // code, with the lights in a uniform block, the lists in a buffer texture
  // and the loops as do-whiles.
  bool fastVariant = false;
  for (const auto& key : shaders.compiledVariants())
    fastVariant |= key.find("lighting.frag") != std::string::npos &&
                   key.find("TILED_LIGHTS") != std::string::npos &&
                   key.find("SPOT_LIGHTS") == std::string::npos &&
                   key.find("POINT_LIGHT_BLOCK") != std::string::npos &&
                   key.find("TILE_LIST_TEXTURE") != std::string::npos &&
                   key.find("BOTTOM_TESTED_LOOPS") != std::string::npos;
  EXPECT_TRUE(fastVariant);
  EXPECT_GT(c.geometry, size.x * size.y / 2);
  EXPECT_LT(c.meanListed, double(lists->lights.points.size())) << "the lists cull something";
}

class MixedLights : public ::testing::Test {
 protected:
  void SetUp() override {
    scene.projection = scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 3.0f,
                                                           float(size.x) / size.y, 0.05f);
    scene.addFloorAndSphere();
    scene.update();
    // 256 lights: ranges 0.2 … 6 m, every 64th unlimited (range 0), every
    // third a spot light pointing somewhere downwards.
    std::mt19937 random(11);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int i = 0; i < 256; ++i) {
      render::PointLight light;
      light.positionView = {-5.0f + 10.0f * unit(random), -1.5f + 4.0f * unit(random),
                            -1.0f - 9.0f * unit(random)};
      light.rangeM = i % 64 == 5 ? 0.0f : 0.2f + 5.8f * unit(random) * unit(random);
      light.radiance = glm::vec3(unit(random), unit(random), unit(random)) *
                       (light.rangeM == 0.0f ? 0.05f : 0.3f);
      if (i % 3 == 0) {
        light.spotDirectionView =
            glm::normalize(glm::vec3(unit(random) - 0.5f, -1.0f, unit(random) - 0.5f));
        light.cosOuter = std::cos(0.3f + 0.6f * unit(random));
        light.cosInner = std::min(1.0f, light.cosOuter + 0.1f);
      }
      lights.points.push_back(light);
    }
    lights.directional = {{glm::normalize(glm::vec3(0.3f, -1, -0.4f)), {0.5f, 0.5f, 0.5f}}};
  }
  const glm::ivec2 size{160, 96};
  test::TestScene scene;
  render::SceneLights lights;
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};
};

TEST_F(MixedLights, TwoHundredFiftySixLightsMatchUnculledLighting) {
  const Comparison c = compareCulledWithUnculled(scene.gbufferInputs(), size, scene.projection,
                                                 lights, {}, shaders, executor);
  print("256 mixed lights", c);
  EXPECT_EQ(c.maxCulledVsUnculled, 0.0);
  EXPECT_EQ(c.maxPathsVsBaseline, 0.0);
  EXPECT_EQ(c.overflowTiles, 0);
  EXPECT_LT(c.meanListed, 256.0);
}

TEST_F(MixedLights, OverflowingTilesShadeWithEveryLight) {
  LightingSettings settings;
  settings.culling.maxLightsPerTile = 8;  // far fewer than the tiles list
  const Comparison c = compareCulledWithUnculled(scene.gbufferInputs(), size, scene.projection,
                                                 lights, settings, shaders, executor, false);
  print("256 mixed lights, lists of 8", c);
  EXPECT_GT(c.overflowTiles, 0);
  EXPECT_EQ(c.maxCulledVsUnculled, 0.0);
}

TEST_F(MixedLights, MoreLightsThanAUniformBlockHoldsReadTheStorageBuffer) {
  const render::SceneLights first = lights;
  while (lights.points.size() <= std::size_t(maxUniformBlockLights))
    lights.points.push_back(first.points[lights.points.size() % first.points.size()]);
  const Comparison c = compareCulledWithUnculled(scene.gbufferInputs(), size, scene.projection,
                                                 lights, {}, shaders, executor, false);
  print("more lights than a uniform block holds", c);
  EXPECT_EQ(c.maxCulledVsUnculled, 0.0);
  for (const auto& key : shaders.compiledVariants())
    EXPECT_EQ(key.find("POINT_LIGHT_BLOCK"), std::string::npos) << key;
}

// A depth plane at z = −planeM over the bottom two tile rows, sky above;
// the lights are placed against tile (1, 0) from the tile's geometry as
// computed here in double.
TEST(LightCulling, TileListsAreConservativeAndCullWhatIsClearlyOutside) {
  const glm::ivec2 size(64, 48);  // 4 × 3 tiles of 16
  const float nearM = 0.05f, planeM = 4.0f;
  const glm::mat4 projection = scene::reversedZInfinitePerspective(
      std::numbers::pi_v<float> / 3.0f, float(size.x) / float(size.y), nearM);
  std::vector<float> depth(std::size_t(size.x) * size.y, 0.0f);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < size.x; ++x) depth[std::size_t(y) * size.x + x] = nearM / planeM;
  auto texture =
      gpu::Texture2D::create("plane depth", {size.x, size.y, gpu::TextureFormat::depth32f});
  ASSERT_TRUE(texture);
  texture->upload(std::as_bytes(std::span(depth)));

  // View position of pixel centre (x, y) on the plane: x = −z·(ndc + P[2][0]) / P[0][0].
  auto positionOf = [&](double px, double py) {
    const double ndcX = px / size.x * 2.0 - 1.0, ndcY = py / size.y * 2.0 - 1.0;
    return glm::dvec3(planeM * (ndcX + projection[2][0]) / projection[0][0],
                      planeM * (ndcY + projection[2][1]) / projection[1][1], -planeM);
  };
  const glm::dvec3 leftCentre = positionOf(16.5, 8.0);  // tile (1,0)'s first pixel column
  const glm::dvec3 leftEdge = positionOf(16.0, 8.0);    // its left edge
  const glm::dvec3 middle = positionOf(24.0, 8.0);      // its middle
  const double r = 0.5;
  const double pixelM = positionOf(17.5, 8.0).x - leftCentre.x;
  ASSERT_LT(pixelM, 0.2 * r) << "a tile spans several ranges' worth of pixels";
  auto light = [](glm::dvec3 at, double range) {
    render::PointLight l;
    l.positionView = glm::vec3(at);
    l.rangeM = float(range);
    return l;
  };
  render::SceneLights lights;
  // 0: reaches the first pixel column of tile (1,0) (0.999 r from its centre).
  lights.points.push_back(light(leftCentre - glm::dvec3(0.999 * r, 0, 0), r));
  // 1: 1.5 r left of the tile's edge: outside tile (1,0), inside tile (0,0).
  lights.points.push_back(light(leftEdge - glm::dvec3(1.5 * r, 0, 0), r));
  // 2: in front of the plane, 0.999 r from it: reaches it.
  lights.points.push_back(light(middle + glm::dvec3(0, 0, 0.999 * r), r));
  // 3: in front of the plane, 1.5 r from it: reaches nothing.
  lights.points.push_back(light(middle + glm::dvec3(0, 0, 1.5 * r), r));
  // 4: unlimited range, far away: every tile with geometry.
  lights.points.push_back(light({1000.0, 1000.0, 1000.0}, 0.0));
  // 5: behind the plane, 0.999 r from it (lights the back: within range).
  lights.points.push_back(light(middle - glm::dvec3(0, 0, 0.999 * r), r));

  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  graph::RenderGraph graph(size);
  const graph::Texture depthHandle = graph.importTexture("depth", *texture);
  auto tiles = addLightCullingPass(graph, shaders,
                                   {.depth = depthHandle,
                                    .projection = projection,
                                    .lights = uploadPointLights(graph, lights.points)});
  ASSERT_TRUE(tiles) << tiles.error().message;
  ASSERT_EQ(tiles->tiles, glm::ivec2(4, 3));
  graph.markOutput(tiles->counts);
  graph.markOutput(tiles->lists);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));
  const auto counts = countsOf(graph.outputTexture(tiles->counts));
  const gpu::Buffer& lists = graph.outputBuffer(tiles->lists);
  const int n = int(lights.points.size());
  using List = std::vector<std::uint32_t>;
  EXPECT_EQ(readTileLights(*tiles, lists, counts, {1, 0}, n), (List{0, 2, 4, 5}));
  const List left = readTileLights(*tiles, lists, counts, {0, 0}, n);
  EXPECT_NE(std::find(left.begin(), left.end(), 0u), left.end());
  EXPECT_NE(std::find(left.begin(), left.end(), 1u), left.end());
  EXPECT_TRUE(std::is_sorted(left.begin(), left.end()));
  for (int x = 0; x < 4; ++x) {
    const List sky = readTileLights(*tiles, lists, counts, {x, 2}, n);
    EXPECT_TRUE(sky.empty()) << "sky tile " << x << " lists " << sky.size() << " lights";
    const List row1 = readTileLights(*tiles, lists, counts, {x, 1}, n);
    EXPECT_NE(std::find(row1.begin(), row1.end(), 4u), row1.end()) << "unlimited range";
    EXPECT_EQ(std::find(row1.begin(), row1.end(), 3u), row1.end());
  }
}

// A 1 m sphere 4 m ahead of a square camera: geometry for the graph tests.
void addOneSphere(test::TestScene& scene) {
  scene.projection = scene::reversedZInfinitePerspective(1.0f, 1.0f, 0.05f);
  scene.add(scene.assets.add(test::makeSphere(1.0f, 8, 16)),
            scene.addMaterial({0.5f, 0.5f, 0.5f}, glm::vec3(0.04f), 16.0f), {0, 0, -4});
  scene.update();
}

TEST(LightCulling, LeftOutWithLightingAndWithoutPointLights) {
  test::TestScene scene;
  addOneSphere(scene);
  gpu::ShaderLibrary shaders;
  render::SceneLights lights;
  lights.points.push_back({});
  {  // A view without the lit image adds no lighting; when lighting is culled, so is the cull pass.
    graph::RenderGraph graph({32, 32});
    DeferredFrameSettings settings;
    settings.composite.view = CompositeView::albedo;  // reads the G-buffer, not the lit image
    auto frame = addDeferredFrame(graph, shaders, scene.gbufferInputs(), lights, settings);
    ASSERT_TRUE(frame) << frame.error().message;
    EXPECT_FALSE(frame->lit.valid()) << "only the final view adds lighting";
    graph::RenderGraph lit({32, 32});
    auto g = addGBufferPass(lit, shaders, scene.gbufferInputs());
    ASSERT_TRUE(g);
    auto l = addLightingPass(
        lit, shaders, {g->depth, g->normals, g->albedo, g->specular, {}, scene.projection, lights});
    ASSERT_TRUE(l);
    lit.markOutput(g->normals);  // lighting's image is not an output
    ASSERT_TRUE(lit.compile());
    std::vector<std::string> culled;
    for (const auto& c : lit.compiled().culled) culled.push_back(c.name);
    EXPECT_NE(std::find(culled.begin(), culled.end(), "lighting"), culled.end());
    EXPECT_NE(std::find(culled.begin(), culled.end(), "light culling"), culled.end());
  }
  {  // No point lights: no cull pass at all.
    graph::RenderGraph graph({32, 32});
    auto frame = addDeferredFrame(graph, shaders, scene.gbufferInputs(), {}, {});
    ASSERT_TRUE(frame);
    EXPECT_FALSE(frame->lightTiles.counts.valid());
    graph.markOutput(frame->display);
    ASSERT_TRUE(graph.compile());
    EXPECT_NE(graph.dump().find("lighting"), std::string::npos);
    EXPECT_EQ(graph.dump().find("light culling"), std::string::npos);
  }
}

TEST(GBufferTargets, AnAoFrameNeitherAllocatesNorWritesAlbedoOrSpecular) {
  test::TestScene scene;
  addOneSphere(scene);
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  render::SceneLights lights;
  lights.points.push_back({});
  DeferredFrameSettings settings;
  settings.ao.mode = AoMode::full;
  settings.composite.view = CompositeView::ao;  // fovea render --view ao
  graph::RenderGraph graph({32, 32});
  auto frame = addDeferredFrame(graph, shaders, scene.gbufferInputs(), lights, settings);
  ASSERT_TRUE(frame) << frame.error().message;
  EXPECT_FALSE(frame->gbuffer.albedo.valid());
  EXPECT_FALSE(frame->gbuffer.specular.valid());
  graph.markOutput(frame->display);
  ASSERT_TRUE(graph.compile(executor.limits()));
  const std::uint64_t before = gpu::textureStats().created;
  ASSERT_TRUE(graph.execute(executor));
  // A fresh executor's pool makes one texture per physical slot, none sRGB.
  EXPECT_EQ(gpu::textureStats().created - before, graph.compiled().slots.size());
  for (const auto& slot : graph.compiled().slots)
    EXPECT_NE(slot.format, gpu::TextureFormat::rgba8_srgb) << slot.describe();
  for (const auto& t : graph.compiled().transients)
    EXPECT_TRUE(t.name != "albedo" && t.name != "specular") << t.name;
  // The G-buffer drew with the variant that has no material outputs.
  for (const auto& key : shaders.compiledVariants()) {
    if (key.find("gbuffer") == std::string::npos) continue;
    EXPECT_EQ(key.find("ALBEDO"), std::string::npos) << key;
    EXPECT_EQ(key.find("SPECULAR"), std::string::npos) << key;
  }
}

}  // namespace
}  // namespace fovea::passes
