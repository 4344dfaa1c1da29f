// The blur pass (addBilateralBlurPass) against the CPU reference blur
// (engine/reference/bilateral_blur_reference.cpp, independent code in
// double precision), both blurring the GPU's own raw SSAO: on the real
// cathedral and dragon-box G-buffers as the bench captures them, and on
// small synthetic images that end inside a 4 × 4 block of an invocation and
// inside a 32 × 32-pixel work group, in x and in y (1 × 1, 3 × 5, 35 × 17, …),
// with sky pixels and borders where neighbours outside the image are
// skipped (a scene asset that is not built is a failure). Measured (llvmpipe,
// Mesa 22.3, 3 runs alike): at most 4.88e-4 everywhere, one R16F step below
// 1 (2^-11), the output's rounding; the bound is two steps (was 1/255).
#include <cstdio>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "engine/reference/bilateral_blur_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"
#include "tests/gpu/support/gl_test.hpp"
#include "tools/bench/camera_choice.hpp"
#include "tools/bench/gbuffer_capture.hpp"

namespace fovea::test {
namespace {

constexpr double tolerance = 0x1p-10;

struct BlurCheck {
  double maxDiff = 1e9;     // |GPU − CPU reference|
  double meanChange = 0.0;  // |blurred − raw|: the blur must have had work to do
};

// Blurs `raw` (or the SSAO of `g` when null) on the GPU and on the CPU.
BlurCheck checkBlur(const SyntheticGBuffer& g, const std::vector<float>* raw = nullptr) {
  SsaoHarness harness;
  const AoImages gpu = harness.run(g, {}, {}, raw);
  auto cpu = reference::bilateralBlurReference(view(g), g.projection, toDouble(gpu.raw), {});
  if (!cpu) {
    ADD_FAILURE() << cpu.error().message;
    return {};
  }
  return {compare(gpu.blurred, *cpu).maxAbs, compare(gpu.blurred, toDouble(gpu.raw)).mean};
}

struct SceneCase {
  const char* file;  // in assets/scenes/
  const char* glb;   // the generated asset it needs, in the build tree
};

class BlurOnScene : public ::testing::TestWithParam<SceneCase> {};

// 1280 × 720, the paper's render size: real edges, thin geometry, grazing
// floors and (in the dragon box) sky around the box.
TEST_P(BlurOnScene, MatchesTheReferenceBlur) {
  const SceneCase& c = GetParam();
  const std::filesystem::path build = FOVEA_BINARY_DIR;
  if (!std::filesystem::exists(build / "assets" / c.glb))
    FAIL() << "assets/" << c.glb << " is not built (the dragon needs tools/setup.sh)";
  scene::LoadedScene loaded;
  auto ok = scene::loadScene(std::filesystem::path(FOVEA_SOURCE_DIR) / "assets/scenes" / c.file,
                             build, loaded);
  ASSERT_TRUE(ok) << ok.error().message;
  const tools::ViewSetup setup = tools::makeViewSetup(tools::sceneCamera(loaded, 0), {1280, 720});
  gpu::ShaderLibrary shaders;
  graph::Executor executor(glContext().info());
  auto captured = tools::captureGBuffer(loaded, setup, shaders, executor);
  ASSERT_TRUE(captured) << captured.error().message;
  const SyntheticGBuffer g{setup.size, setup.projection, captured->depth, captured->encodedNormals,
                           captured->normals};
  int sky = 0;
  for (float d : g.depth) sky += d == 0.0f;
  const BlurCheck check = checkBlur(g);
  std::printf("%s %dx%d (%d sky pixels): blur max |gpu-cpu| %.6f, mean change %.4f\n",
              loaded.name.c_str(), g.size.x, g.size.y, sky, check.maxDiff, check.meanChange);
  EXPECT_LE(check.maxDiff, tolerance);
  EXPECT_GT(check.meanChange, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Scenes, BlurOnScene,
                         ::testing::Values(SceneCase{"cathedral.json", "cathedral.glb"},
                                           SceneCase{"dragon_box.json", "dragon.glb"}),
                         [](const auto& param) {
                           return param.index == 0 ? "cathedral" : "dragon_box";
                         });

class BlurOnSmallImage : public ::testing::TestWithParam<glm::ivec2> {};

// A box on an oblique floor with a band of sky, raw AO random in [0, 1]
// (every neighbour's value matters), at sizes that end inside a block and a
// work group.
TEST_P(BlurOnSmallImage, MatchesTheReferenceBlurAtBordersAndSky) {
  const glm::ivec2 size = GetParam();
  SyntheticScene s = boxOnFloorScene();
  s.target = {0.0, 0.2, 0.0};
  SyntheticGBuffer g = rayCast(s, size);
  // Sky in every seventh pixel and in a full column, whatever the scene shows.
  for (std::size_t i = 0; i < g.depth.size(); i += 7) g.depth[i] = 0.0f;
  for (int y = 0; y < size.y; ++y)
    g.depth[static_cast<std::size_t>(y * size.x + size.x / 2)] = 0.0f;
  std::mt19937 random(static_cast<unsigned>(size.x * 1000 + size.y));
  std::uniform_int_distribution<int> level(0, 1024);
  std::vector<float> raw(g.depth.size());
  for (float& v : raw) v = static_cast<float>(level(random)) / 1024.0f;  // exact in R16F
  const BlurCheck check = checkBlur(g, &raw);
  std::printf("%dx%d: blur max |gpu-cpu| %.6f, mean change %.4f\n", size.x, size.y, check.maxDiff,
              check.meanChange);
  EXPECT_LE(check.maxDiff, tolerance);
  if (size != glm::ivec2(1, 1)) {
    EXPECT_GT(check.meanChange, 0.01);
  }
}

INSTANTIATE_TEST_SUITE_P(Sizes, BlurOnSmallImage,
                         ::testing::Values(glm::ivec2{1, 1}, glm::ivec2{3, 5}, glm::ivec2{2, 9},
                                           glm::ivec2{5, 3}, glm::ivec2{7, 9}, glm::ivec2{17, 9},
                                           glm::ivec2{33, 31}, glm::ivec2{35, 17},
                                           glm::ivec2{66, 38}, glm::ivec2{97, 61}),
                         [](const auto& param) {
                           return std::to_string(param.param.x) + "x" +
                                  std::to_string(param.param.y);
                         });

}  // namespace
}  // namespace fovea::test
