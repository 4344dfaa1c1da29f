// SSAO properties that hold independently of both the shader and the CPU
// reference: flat surfaces are unoccluded, a symmetric corner darkens
// symmetrically, screen edges do not darken, more samples converge, and
// extreme depths and normals stay finite.
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "engine/passes/ao_input.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

namespace fovea::test {
namespace {

double minOf(const std::vector<float>& v) {
  double m = 1.0;
  for (float x : v) m = std::min(m, static_cast<double>(x));
  return m;
}

void expectFiniteInUnitRange(const std::vector<float>& v, const char* what) {
  int bad = 0;
  for (float x : v) bad += !(std::isfinite(x) && x >= 0.0f && x <= 1.0f);
  EXPECT_EQ(bad, 0) << what;
}

TEST(SsaoAnalytic, AWallFacingTheCameraIsUnoccludedEverywhere) {
  SsaoHarness harness;
  for (double distance : {0.3, 4.0, 300.0}) {
    const SyntheticGBuffer g = rayCast(facingWallScene(distance), {96, 64});
    const AoImages ao = harness.run(g, {});
    EXPECT_EQ(minOf(ao.raw), 1.0) << distance;  // includes every edge pixel
    EXPECT_EQ(minOf(ao.blurred), 1.0) << distance;
  }
}

// Mirror pixels see mirrored kernels only in expectation (the kernel and the
// noise are not mirror-symmetric), so compare 4 × 4 block means: each block
// holds all 16 noise rotations, i.e. 16 × 64 directions per block.
TEST(SsaoAnalytic, AConcaveEdgeDarkensMirrorPixelsEqually) {
  const glm::ivec2 size(128, 64);
  const SyntheticGBuffer g = rayCast(concaveEdgeScene(), size);
  passes::SsaoSettings settings;
  settings.kernelSize = settings.sampleCount = 64;
  SsaoHarness harness;
  const AoImages ao = harness.run(g, settings);
  ASSERT_FALSE(ao.raw.empty());
  auto blockMean = [&](int bx, int by) {
    double sum = 0;
    for (int y = by * 4; y < by * 4 + 4; ++y)
      for (int x = bx * 4; x < bx * 4 + 4; ++x)
        sum += ao.raw[static_cast<std::size_t>(y * size.x + x)];
    return sum / 16.0;
  };
  const int blocksX = size.x / 4;
  double worst = 0;
  for (int by = 1; by < size.y / 4 - 1; ++by)
    for (int bx = 0; bx < blocksX / 2; ++bx)
      worst = std::max(worst, std::abs(blockMean(bx, by) - blockMean(blocksX - 1 - bx, by)));
  // The blocks just left and right of the edge (x = 60..67).
  const double atEdge =
      0.5 * (blockMean(blocksX / 2 - 1, size.y / 8) + blockMean(blocksX / 2, size.y / 8));
  const double farAway = blockMean(0, size.y / 8);
  std::printf(
      "concave edge: block mean AO at the edge %.4f, at the screen side %.6f, worst "
      "mirror difference %.4f\n",
      atEdge, farAway, worst);
  // The edge darkens (measured 0.933, 3 runs alike: a darkening of 0.067),
  // by at least 3/4 of that: < 1 − 0.75·0.067 = 0.95. It cannot fall to 0.5:
  // only at the edge itself does the other wall hide half the hemisphere,
  // and these blocks lie 0.5-7.5 pixels from it.
  EXPECT_LT(atEdge, 0.95);
  EXPECT_GT(atEdge, 0.5);
  // 1.4 m from the edge with a 0.5 m radius, no sample reaches the other
  // wall: a plane, exactly open (as the facing wall above; measured 1).
  EXPECT_EQ(farAway, 1.0);
  // Measured 0.0010; the bound 4x.
  EXPECT_LT(worst, 4e-3);
}

// A floor seen obliquely runs off every screen edge; samples that leave the
// screen are dropped, so edge pixels are as open as interior ones.
TEST(SsaoAnalytic, NoDarkBorderWhereSamplesLeaveTheScreen) {
  SyntheticScene s;
  s.eye = {0.0, 1.0, 0.0};
  s.target = {0.0, 0.0, -0.8};  // 51° down: the top row still sees the floor 22° below the horizon
  s.planes = {floorPlane};
  const SyntheticGBuffer g = rayCast(s, {96, 64});
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {});
  double border = 1.0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x)
      if (x < 2 || y < 2 || x >= 94 || y >= 62)
        border =
            std::min(border, static_cast<double>(ao.raw[static_cast<std::size_t>(y * 96 + x)]));
  std::printf("oblique floor: min AO on the 2-pixel border %.4f, anywhere %.4f\n", border,
              minOf(ao.raw));
  // A plane occludes nothing: exactly 1 (measured), as the facing wall.
  EXPECT_EQ(border, 1.0);
  EXPECT_EQ(minOf(ao.raw), 1.0);
}

TEST(SsaoAnalytic, MoreSamplesComeCloserToTheSixtyFourSampleResult) {
  const SyntheticGBuffer g = rayCast(boxOnFloorScene(), {128, 96});
  SsaoHarness harness;
  passes::SsaoSettings settings;
  settings.kernelSize = settings.sampleCount = 64;
  const std::vector<double> full = toDouble(harness.run(g, settings).raw);
  double previous = 1e9;
  for (int n : {2, 4, 8, 16, 32}) {
    settings.sampleCount = n;
    const Difference d = compare(harness.run(g, settings).raw, full);
    std::printf("box on floor: %2d of 64 samples: mean |AO - AO64| %.4f\n", n, d.mean);
    EXPECT_LT(d.mean, previous) << n;
    previous = d.mean;
  }
}

// The kernel does not depend on its size, so the first 32 of 64 are the
// 32-sample kernel: GD-SSAO's N = 32 must equal full 32-sample SSAO bit for bit.
TEST(SsaoAnalytic, ThirtyTwoOfSixtyFourEqualsTheThirtyTwoSampleKernelExactly) {
  const SyntheticGBuffer g = rayCast(boxCornerScene(), {96, 64});
  SsaoHarness harness;
  passes::SsaoSettings k32, k64;
  k64.kernelSize = 64;
  EXPECT_EQ(harness.run(g, k32).raw, harness.run(g, k64).raw);
}

TEST(SsaoStiff, NearPlaneAtOneMillimetre) {
  SyntheticScene s = boxCornerScene();
  s.nearM = 0.001f;
  s.eye = {-1.9995, 0.0005, -1.9995};  // 0.5 mm from all three surfaces
  s.target = {0.0, 0.5, 0.0};
  const SyntheticGBuffer g = rayCast(s, {64, 64});
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {});
  expectFiniteInUnitRange(ao.raw, "raw");
  expectFiniteInUnitRange(ao.blurred, "blurred");
  const Difference d = compare(ao.raw, cpuSsao(g, {}));
  std::printf("near plane 1 mm: over 1/255 %.3f%%, mean %.2e, max %.2e\n", 100 * d.shareOver1Of255,
              d.mean, d.maxAbs);
  // Measured: none over 1/255, mean 0; a bound of two R16F steps below 1
  // for any pixel (the GPU's half-float output against double).
  EXPECT_LE(d.maxAbs, 1e-3);
}

// Near 0.001, floor 1.7 m below the eye, out to the horizon: reversed-Z depth
// falls towards 0 and one pixel spans kilometres near the horizon.
TEST(SsaoStiff, GrazingFloorToTenThousandMetresAndSkyStayOpen) {
  const glm::ivec2 size(128, 96);
  const SyntheticGBuffer g = rayCast(grazingFloorScene(size), size);
  double farthest = 0;
  int sky = 0;
  for (float d : g.depth) {
    if (d > 0) farthest = std::max(farthest, static_cast<double>(g.projection[3][2]) / d);
    sky += d == 0.0f;
  }
  ASSERT_GT(farthest, 1e4);
  ASSERT_GT(sky, 0);
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {});
  expectFiniteInUnitRange(ao.raw, "raw");
  for (std::size_t i = 0; i < g.depth.size(); ++i)
    if (g.depth[i] == 0.0f) {
      ASSERT_EQ(ao.raw[i], 1.0f) << "sky pixel " << i;
    }
  std::printf("grazing floor to %.0f m: min raw AO %.4f, min blurred AO %.4f\n", farthest,
              minOf(ao.raw), minOf(ao.blurred));
  // Issue 4 asked for AO >= 0.98 everywhere. Comparing against the texel
  // centre's depth gave 0.9375 raw (2 of 32 samples self-occluded near
  // grazing); against the texel's tangent plane it is exactly 1 (measured),
  // a plane however grazing, as GTAO's.
  EXPECT_EQ(minOf(ao.raw), 1.0);
  EXPECT_EQ(minOf(ao.blurred), 1.0);
}

TEST(SsaoStiff, WallAtGrazingNormalsAndCorruptTexels) {
  SyntheticScene s;
  s.eye = {0.0, 0.0, 0.0};
  s.target = {0.0, 0.0, -1.0};
  s.planes = {{{1.0, 0, 0}, {-1, 0, 0}}, {{-1.0, 0, 0}, {1, 0, 0}}};  // a corridor
  SyntheticGBuffer g = rayCast(s, {96, 64});
  // Corrupt texels a broken G-buffer could hold: NaN, infinite and > 1 depth.
  g.depth[100] = std::numeric_limits<float>::quiet_NaN();
  g.depth[200] = std::numeric_limits<float>::infinity();
  g.depth[300] = 7.0f;
  g.depth[400] = 1e-38f;
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {});
  expectFiniteInUnitRange(ao.raw, "raw");
  expectFiniteInUnitRange(ao.blurred, "blurred");
}

TEST(SsaoSettingsCheck, BadSettingsAndInputsAreClearErrors) {
  SsaoHarness harness;
  graph::RenderGraph graph({8, 8});
  auto depth = gpu::Texture2D::create("d", {8, 8, gpu::TextureFormat::depth32f});
  auto normals = gpu::Texture2D::create("n", {8, 8, gpu::TextureFormat::rg16f});
  ASSERT_TRUE(depth && normals);
  const glm::mat4 projection = rayCast(facingWallScene(1), {8, 8}).projection;
  const graph::Texture depthHandle = graph.importTexture("depth", *depth);
  const graph::Texture normalHandle = graph.importTexture("normals", *normals);
  auto aoInput =
      passes::addAoInputPass(graph, harness.shaders(), {depthHandle, normalHandle, projection});
  ASSERT_TRUE(aoInput) << aoInput.error().message;
  const passes::SsaoInputs inputs{*aoInput, projection};
  auto errorOf = [&](passes::SsaoSettings s, passes::SsaoInputs in) {
    auto r = passes::addSsaoPass(graph, harness.shaders(), in, s);
    return r ? std::string() : r.error().message;
  };
  passes::SsaoSettings s;
  s.kernelSize = 65;
  EXPECT_NE(errorOf(s, inputs).find("kernel size 65"), std::string::npos);
  s = {};
  s.sampleCount = 33;
  EXPECT_NE(errorOf(s, inputs).find("sample count 33"), std::string::npos);
  s.sampleCount = 0;
  EXPECT_NE(errorOf(s, inputs).find("sample count 0"), std::string::npos);
  s = {};
  s.radiusM = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(errorOf(s, inputs).find("radius"), std::string::npos);
  s = {};
  s.biasM = -1;
  EXPECT_NE(errorOf(s, inputs).find("bias"), std::string::npos);
  s = {};
  s.budget = foveation::uniformSampleBudget(8);
  s.budget->minSamples = 9;
  EXPECT_NE(errorOf(s, inputs).find("sample budget [9, 8]"), std::string::npos);
  passes::SsaoInputs conventional = inputs;
  conventional.projection[2][2] = -1.0f;
  EXPECT_NE(errorOf({}, conventional).find("reversed-Z"), std::string::npos);
  EXPECT_NE(errorOf({}, {}).find("needs the decoded AO input"), std::string::npos);
  auto badInput = passes::addAoInputPass(graph, harness.shaders(), {});
  ASSERT_FALSE(badInput);
  EXPECT_NE(badInput.error().message.find("needs depth and normal"), std::string::npos);
  auto blur = passes::addBilateralBlurPass(graph, harness.shaders(),
                                           {depthHandle, *aoInput, projection}, {0.0f, 30.0f});
  ASSERT_FALSE(blur);
  EXPECT_NE(blur.error().message.find("depth threshold"), std::string::npos);
  auto noInput =
      passes::addBilateralBlurPass(graph, harness.shaders(), {depthHandle, {}, projection});
  ASSERT_FALSE(noInput);
  EXPECT_NE(noInput.error().message.find("decoded AO input"), std::string::npos);
}

// Full-frame and gaze-dependent SSAO must be one compiled program, so the
// fovea's equality with full-frame SSAO cannot depend on a driver compiling
// two variants alike. A budget whose every pixel gets 12 samples gives what
// the uniform count 12 gives, exactly.
TEST(SsaoSettingsCheck, UniformAndBudgetedCountsRunOneProgram) {
  SsaoHarness harness;
  const SyntheticGBuffer g = rayCast(concaveEdgeScene(), {48, 32});
  passes::SsaoSettings uniform;
  uniform.sampleCount = 12;
  passes::SsaoSettings budgeted;
  budgeted.budget = foveation::uniformSampleBudget(12);
  budgeted.sampleCount = 32;  // ignored when a budget is given
  const AoImages a = harness.run(g, uniform);
  const AoImages b = harness.run(g, budgeted);
  ASSERT_EQ(a.raw.size(), b.raw.size());
  EXPECT_EQ(a.raw, b.raw);
  int ssaoPrograms = 0;
  for (const std::string& key : harness.shaders().compiledVariants())
    ssaoPrograms += key.find("ssao.frag") != std::string::npos;
  EXPECT_EQ(ssaoPrograms, 1);
}

}  // namespace
}  // namespace fovea::test
