// The horizon-based AO pass (shaders/gtao.frag) against its independent CPU
// reference (engine/reference/gtao_reference.cpp, double precision, slice
// visibility integrated numerically) at every pixel of synthetic G-buffers,
// and on the stiff and extreme cases of docs/ssao.md.
//
// Tolerance: the GPU works in fp32 and stores R16F (≤ 2.4e-4 rounding); the
// reference in double, from the same half-rounded normals. A step lands in
// a texel by flooring its screen position, so a step within float rounding
// of a texel border can pick the neighbour and move that slice's horizon:
// such pixels must stay rare (the bounds are set above what is measured,
// printed by the test, and the bounds name what was measured).
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "engine/reference/gtao_reference.hpp"
#include "engine/reference/octahedral.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

namespace fovea::test {
namespace {

reference::GtaoReferenceSettings referenceSettings(const passes::GtaoSettings& s) {
  reference::GtaoReferenceSettings r;
  r.radiusM = s.radiusM;
  r.falloffFraction = s.falloffFraction;
  r.thicknessBlend = s.thicknessBlend;
  r.thicknessM = s.thicknessM;
  r.sampleCount = s.sampleCount;
  r.frameIndex = s.frameIndex;
  return r;
}

std::vector<double> cpuGtao(const SyntheticGBuffer& g, const passes::GtaoSettings& s) {
  auto ao = reference::gtaoReference(view(g), g.projection, referenceSettings(s));
  EXPECT_TRUE(ao.has_value()) << ao.error().message;
  return ao ? *ao : std::vector<double>(g.depth.size(), 0.0);
}

passes::GtaoSettings withSamples(int n) {
  passes::GtaoSettings s;
  s.sampleCount = n;
  return s;
}

void expectFiniteInUnitRange(const std::vector<float>& ao, const char* what) {
  ASSERT_FALSE(ao.empty()) << what;
  for (std::size_t i = 0; i < ao.size(); ++i) {
    ASSERT_TRUE(std::isfinite(ao[i])) << what << ": pixel " << i;
    ASSERT_GE(ao[i], 0.0f) << what << ": pixel " << i;
    ASSERT_LE(ao[i], 1.0f) << what << ": pixel " << i;
  }
}

struct MatchCase {
  const char* name;
  SyntheticScene scene;
  passes::GtaoSettings settings;
};

class GtaoMatchesReference : public ::testing::TestWithParam<MatchCase> {};

TEST_P(GtaoMatchesReference, AtEveryPixel) {
  const MatchCase& c = GetParam();
  const SyntheticGBuffer g = rayCast(c.scene, {160, 120});
  SsaoHarness harness;
  const std::vector<float> gpu = harness.runGtao(g, c.settings);
  ASSERT_EQ(gpu.size(), g.depth.size());
  const std::vector<double> cpu = cpuGtao(g, c.settings);
  const Difference d = compare(gpu, cpu);
  std::printf(
      "%-16s N %2d falloff %.1f thickness %.2f frame %u: max |gpu-cpu| %.5f, mean %.2e, "
      "over 1/255 %.3f%%\n",
      c.name, c.settings.sampleCount, c.settings.falloffFraction, c.settings.thicknessBlend,
      c.settings.frameIndex, d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
  // Measured (llvmpipe, Mesa 22.3, 3 runs alike) over the nine cases: no pixel
  // over 1/255, max 5.5e-4 (one R16F step below 1, 4.9e-4, plus float
  // rounding), mean ≤ 4.0e-5. Bounds about 2-4x that: max ≤ 1e-3 (two R16F
  // steps), mean ≤ 1.5e-4.
  EXPECT_LE(d.maxAbs, 1e-3);
  EXPECT_LE(d.mean, 1.5e-4);
  // The scene must actually be occluded somewhere, or the match proves little.
  double minAo = 1.0;
  for (double v : cpu) minAo = std::min(minAo, v);
  EXPECT_LT(minAo, 0.7) << c.name;
}

passes::GtaoSettings variant(int n, float falloff, float thickness, std::uint32_t frame) {
  passes::GtaoSettings s = withSamples(n);
  s.falloffFraction = falloff;
  s.thicknessBlend = thickness;
  s.frameIndex = frame;
  return s;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GtaoMatchesReference,
    ::testing::Values(MatchCase{"box corner", boxCornerScene(), withSamples(32)},
                      MatchCase{"box on floor", boxOnFloorScene(), withSamples(32)},
                      MatchCase{"sphere on floor", sphereOnFloorScene(), withSamples(32)},
                      MatchCase{"concave edge", concaveEdgeScene(), withSamples(32)},
                      MatchCase{"box on floor", boxOnFloorScene(), withSamples(64)},
                      MatchCase{"box corner", boxCornerScene(), withSamples(2)},
                      MatchCase{"sphere on floor", sphereOnFloorScene(), withSamples(11)},
                      MatchCase{"box on floor", boxOnFloorScene(), variant(32, 0.0f, 0.0f, 0)},
                      MatchCase{"box on floor", boxOnFloorScene(), variant(24, 0.6f, 0.5f, 7)}),
    [](const auto& param) { return "case" + std::to_string(param.index); });

// A plane occludes nothing: every pixel exactly 1 (R16F), frontal and
// oblique, for any budget and frame.
TEST(GtaoAnalytic, PlanesAreExactlyOpen) {
  SyntheticScene oblique;
  oblique.eye = {0.0, 1.6, 0.0};
  oblique.target = {0.0, 0.0, -3.0};
  oblique.planes = {floorPlane};
  SsaoHarness harness;
  for (const auto& [name, scene] :
       {std::pair{"frontal wall", facingWallScene(3.0)}, std::pair{"oblique floor", oblique}}) {
    const SyntheticGBuffer g = rayCast(scene, {96, 64});
    for (int n : {2, 8, 32})
      for (std::uint32_t frame : {0u, 7u}) {
        passes::GtaoSettings s = withSamples(n);
        s.frameIndex = frame;
        const std::vector<float> ao = harness.runGtao(g, s);
        ASSERT_EQ(ao.size(), g.depth.size());
        int below = 0;
        float lowest = 1.0f;
        for (float v : ao) {
          below += v != 1.0f;
          lowest = std::min(lowest, v);
        }
        const std::vector<double> cpu = cpuGtao(g, s);
        double cpuLowest = 1.0;
        for (double v : cpu) cpuLowest = std::min(cpuLowest, v);
        EXPECT_EQ(below, 0) << name << " N " << n << " frame " << frame << ": lowest " << lowest
                            << " cpu lowest " << cpuLowest;
      }
  }
}

TEST(GtaoStiff, GrazingFloorToTenThousandMetresAndSkyStayOpen) {
  const glm::ivec2 size(128, 96);
  const SyntheticGBuffer g = rayCast(grazingFloorScene(size), size);
  SsaoHarness harness;
  const std::vector<float> ao = harness.runGtao(g, {});
  expectFiniteInUnitRange(ao, "grazing floor");
  float lowest = 1.0f;
  for (float v : ao) lowest = std::min(lowest, v);
  std::printf("grazing floor: min AO %.6f\n", lowest);
  EXPECT_EQ(lowest, 1.0f);  // a plane, however grazing
}

TEST(GtaoStiff, CorruptTexelsAreSkyAndNothingIsNaN) {
  SyntheticScene s = boxCornerScene();
  SyntheticGBuffer g = rayCast(s, {96, 64});
  const std::size_t corrupt[] = {100, 2000, 3000, 4000};
  g.depth[corrupt[0]] = std::numeric_limits<float>::quiet_NaN();
  g.depth[corrupt[1]] = -std::numeric_limits<float>::infinity();
  g.depth[corrupt[2]] = std::numeric_limits<float>::infinity();
  g.depth[corrupt[3]] = 7.0f;
  SsaoHarness harness;
  const std::vector<float> ao = harness.runGtao(g, {});
  expectFiniteInUnitRange(ao, "corrupt texels");
  EXPECT_EQ(ao[corrupt[0]], 1.0f) << "NaN depth is sky";
  EXPECT_EQ(ao[corrupt[1]], 1.0f) << "-inf depth is sky";
}

TEST(GtaoStiff, ExtremeRadiiTinyTargetsAndAwayNormals) {
  SsaoHarness harness;
  const SyntheticGBuffer corner = rayCast(boxCornerScene(), {64, 48});
  for (float radius : {0.001f, 100.0f}) {
    passes::GtaoSettings s;
    s.radiusM = radius;
    const std::vector<float> ao = harness.runGtao(corner, s);
    expectFiniteInUnitRange(ao, "extreme radius");
    const Difference d = compare(ao, cpuGtao(corner, s));
    std::printf("radius %g m: max |gpu-cpu| %.5f, mean %.2e\n", radius, d.maxAbs, d.mean);
    // Measured: 0 at 1 mm, mean 1.07e-4 and max 5.3e-4 at 100 m; bounds ~3x
    // and two R16F steps.
    EXPECT_LE(d.mean, 3e-4) << radius;
    EXPECT_LE(d.maxAbs, 1e-3) << radius;
    if (radius < 0.01f) {
      for (float v : ao) ASSERT_EQ(v, 1.0f) << "a 1 mm radius covers less than a pixel";
    }
  }
  for (glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(3, 2), glm::ivec2(2, 9)}) {
    const SyntheticGBuffer g = rayCast(boxCornerScene(), size);
    passes::GtaoSettings s;
    s.radiusM = 100.0f;
    expectFiniteInUnitRange(harness.runGtao(g, s), "tiny target");
  }
  // Normals facing away from the eye are turned towards it: the image is
  // the reference's for the same flipped normals, and close to the original
  // (−n rounds to half precision apart from n).
  SyntheticGBuffer away = corner;
  for (std::size_t i = 0; i < away.normals.size(); ++i) {
    away.encodedNormals[i] =
        reference::roundToHalf(reference::octahedralEncode(-corner.normals[i]));
    away.normals[i] = reference::octahedralDecode(away.encodedNormals[i]);
  }
  const std::vector<float> flipped = harness.runGtao(away, {});
  const Difference toReference = compare(flipped, cpuGtao(away, {}));
  const Difference toOriginal = compare(flipped, toDouble(harness.runGtao(corner, {})));
  std::printf("normals facing away: mean |gpu-cpu| %.2e; against unflipped max %.5f, mean %.2e\n",
              toReference.mean, toOriginal.maxAbs, toOriginal.mean);
  // Measured: 3.9e-5 against the reference, 1.0e-5 against the unflipped
  // image; bounds 3-4x.
  EXPECT_LE(toReference.mean, 1.2e-4);
  EXPECT_LE(toOriginal.mean, 4e-5);
}

// A pole one pixel wide in front of a wall: the thickness blend lets its
// shadow fade behind it, and never darkens.
TEST(GtaoStiff, OnePixelPoleAndTheThicknessBlend) {
  SyntheticScene s = facingWallScene(3.0);
  const glm::ivec2 size(96, 64);
  // One pixel at 3 m with a 1 rad field of view is 2·3·tan(0.5)/64 ≈ 5 cm.
  s.boxes = {{{-0.025, -2.0, -0.3}, {0.025, 2.0, -0.25}}};
  s.boxes[0].min.z = 0.25;
  s.boxes[0].max.z = 0.3;
  const SyntheticGBuffer g = rayCast(s, size);
  SsaoHarness harness;
  passes::GtaoSettings solid, thin;
  thin.thicknessBlend = 0.5f;
  const std::vector<float> a = harness.runGtao(g, solid), b = harness.runGtao(g, thin);
  ASSERT_EQ(a.size(), b.size());
  double sumA = 0, sumB = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_GE(b[i], a[i] - 2.5e-4f) << "pixel " << i;  // R16F rounding
    sumA += a[i];
    sumB += b[i];
  }
  std::printf("pole: mean AO %.4f solid, %.4f with thickness blend 0.5\n", sumA / a.size(),
              sumB / b.size());
  EXPECT_LT(sumA / a.size(), 1.0);
  const Difference d = compare(b, cpuGtao(g, thin));
  std::printf("pole with thickness blend: max |gpu-cpu| %.5f, mean %.2e, over 1/255 %.3f%%\n",
              d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
  // A one-pixel pole puts steps on its edges, where float and double could
  // floor to different texels (0.65 % of pixels over 1/255 and a mean of
  // 1.06e-3 before the decoded AO input). Measured now: none over 1/255, max
  // 5.1e-4 (one R16F step), mean 2.7e-5; bounds two R16F steps and ~4x.
  EXPECT_LE(d.maxAbs, 1e-3);
  EXPECT_LE(d.mean, 1e-4);
}

TEST(GtaoSettingsCheck, BadSettingsAreClearErrors) {
  SsaoHarness harness;
  graph::RenderGraph graph({8, 8});
  const SyntheticGBuffer g = rayCast(facingWallScene(3.0), {8, 8});
  auto expectError = [&](passes::GtaoSettings s, const char* word) {
    graph::Texture input =
        graph.importTexture("x", *gpu::Texture2D::create("x", {8, 8, gpu::TextureFormat::rgba32f}));
    auto r = passes::addGtaoPass(graph, harness.shaders(), {input, g.projection}, s);
    ASSERT_FALSE(r.has_value()) << word;
    EXPECT_NE(r.error().message.find(word), std::string::npos) << r.error().message;
  };
  passes::GtaoSettings s;
  s.radiusM = -1.0f;
  expectError(s, "radius");
  s = {};
  s.falloffFraction = 3.0f;
  expectError(s, "falloff");
  s = {};
  s.thicknessBlend = 1.0f;
  expectError(s, "thickness");
  s = {};
  s.sampleCount = 65;
  expectError(s, "sample count");
  auto r = passes::addGtaoPass(graph, harness.shaders(), {{}, g.projection}, {});
  EXPECT_FALSE(r.has_value());
}

}  // namespace
}  // namespace fovea::test
