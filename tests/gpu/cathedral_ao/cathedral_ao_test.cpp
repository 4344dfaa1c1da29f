// The cathedral from a fixed camera in the nave: the G-buffer is rendered
// from the real mesh, then SSAO on the GPU is compared with the CPU
// reference run on the same read-back G-buffer.
#include <numbers>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/ecs/world.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/reference/octahedral.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "engine/render/frame_lists.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

TEST(CathedralAo, GpuSsaoMatchesTheCpuReference) {
  ecs::World world;
  scene::SceneAssets assets;
  const std::string file = std::string(FOVEA_GENERATED_ASSETS_DIR) + "/cathedral.glb";
  auto imported = scene::importGltf(file, world, assets);
  ASSERT_TRUE(imported) << imported.error().message;
  scene::updateWorldTransforms(world);
  scene::updateWorldBounds(world);

  const glm::ivec2 size(192, 108);
  // In the nave (docs/cathedral.md), looking down it towards the apse.
  const glm::mat4 view =
      glm::lookAt(glm::vec3(-2.0f, 1.7f, -6.0f), glm::vec3(1.0f, 2.5f, -20.0f), glm::vec3(0, 1, 0));
  const glm::mat4 projection = scene::reversedZInfinitePerspective(
      std::numbers::pi_v<float> / 3.0f, float(size.x) / float(size.y), 0.05f);
  render::GpuSceneCache gpuScene;
  auto lists = render::collectFrameLists(world, assets, gpuScene, view, projection,
                                         /*useTextures=*/false);
  ASSERT_TRUE(lists) << lists.error().message;
  gpu::ShaderLibrary shaders;
  graph::Executor executor(test::glContext().info());
  graph::RenderGraph graph(size);
  DeferredFrameSettings settings;
  settings.ao.mode = AoMode::full;
  settings.ao.estimator = AoEstimator::hemisphere;  // against the SSAO reference
  settings.ao.blur = false;
  auto frame =
      addDeferredFrame(graph, shaders, {lists->draws, view, projection}, lists->lights, settings);
  ASSERT_TRUE(frame) << frame.error().message;
  graph.markOutput(frame->gbuffer.depth);
  graph.markOutput(frame->gbuffer.normals);
  graph.markOutput(frame->aoRaw);
  ASSERT_TRUE(graph.compile(executor.limits()));
  ASSERT_TRUE(graph.execute(executor));

  const auto depth = graph.outputTexture(frame->gbuffer.depth).readFloats();
  const auto encoded = graph.outputTexture(frame->gbuffer.normals).readFloats();
  const auto gpuAo = graph.outputTexture(frame->aoRaw).readFloats();
  std::vector<glm::vec3> normals;
  for (size_t i = 0; i < encoded.size(); i += 2)
    normals.push_back(reference::octahedralDecode({encoded[i], encoded[i + 1]}));
  int sky = 0;
  for (float d : depth) sky += d == 0.0f;
  ASSERT_LT(sky, size.x * size.y / 2) << "the camera must see the cathedral";

  auto kernel = ao::ssaoKernel(32);
  ASSERT_TRUE(kernel);
  const SsaoTuning& s = settings.ao.ssao;
  auto cpu =
      reference::ssaoReference({size, depth, normals}, projection, *kernel, ao::ssaoRotationNoise(),
                               {settings.ao.radiusM, s.biasM, s.biasDepthFactor, 32, {}});
  ASSERT_TRUE(cpu) << cpu.error().message;
  const test::Difference d = test::compare(gpuAo, *cpu);
  double meanAo = 0;
  for (float v : gpuAo) meanAo += v;
  meanAo /= static_cast<double>(gpuAo.size());
  std::printf(
      "cathedral %dx%d: mean AO %.3f; GPU vs CPU: max |diff| %.5f, mean %.2e, %.3f%% over "
      "1/255\n",
      size.x, size.y, meanAo, d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
  EXPECT_LT(meanAo, 0.99) << "columns, arches and pews must occlude somewhere";
  // Measured (llvmpipe, Mesa 22.3, 3 runs alike): max 4.9e-4, one R16F step
  // below 1 (2^-11), and mean 3.9e-5. Bounds: two steps and ~4x the mean.
  EXPECT_LE(d.maxAbs, 1e-3);
  EXPECT_LE(d.mean, 1.5e-4);
}

}  // namespace
}  // namespace fovea::passes
