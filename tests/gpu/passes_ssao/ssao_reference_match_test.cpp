// The SSAO and blur passes against their independent CPU references
// (engine/reference, double precision) on synthetic G-buffers.
//
// Tolerance: the GPU works in fp32 and stores R16F (one step is 2^-11 =
// 4.9e-4 just below 1); the reference in double. Each sample's occlusion
// test is a step, so a pixel whose sample lands within float rounding of a
// texel border or of the bias threshold flips by one sample's weight (1/N of
// the AO). Measured on llvmpipe (Mesa 22.3, 3 runs alike), over the six cases:
//   raw SSAO: at most 1 pixel of 19,200 over 1/255 (5.2e-5), mean ≤ 8.7e-6;
//   blur:     max 4.9e-4 (one R16F step), mean ≤ 4.8e-5.
// The bounds are 3-4x that: raw at most 4 pixels over 1/255 (2.1e-4) and
// mean ≤ 3e-5; blur max ≤ 1e-3 (two R16F steps) and mean ≤ 1.5e-4.
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/reference/bilateral_blur_reference.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

namespace fovea::test {
namespace {

struct MatchCase {
  const char* name;
  SyntheticScene scene;
  int kernelSize, sampleCount;
};

class SsaoMatchesReference : public ::testing::TestWithParam<MatchCase> {};

void print(const char* what, const MatchCase& c, const Difference& d) {
  std::printf(
      "%-12s %-16s kernel %2d samples %2d: max |gpu-cpu| %.5f, mean %.2e, over 1/255 %.3f%%\n",
      what, c.name, c.kernelSize, c.sampleCount, d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
}

TEST_P(SsaoMatchesReference, RawAndBlurredAo) {
  const MatchCase& c = GetParam();
  const SyntheticGBuffer g = rayCast(c.scene, {160, 120});
  passes::SsaoSettings settings;
  settings.kernelSize = c.kernelSize;
  settings.sampleCount = c.sampleCount;
  SsaoHarness harness;
  const AoImages gpu = harness.run(g, settings);
  ASSERT_FALSE(gpu.raw.empty());
  const std::vector<double> cpuRaw = cpuSsao(g, settings);
  const Difference raw = compare(gpu.raw, cpuRaw);
  print("raw SSAO", c, raw);
  EXPECT_LE(raw.shareOver1Of255, 4.0 / (160 * 120));
  EXPECT_LE(raw.mean, 3e-5);

  // The blur alone: the reference blurs the GPU's own raw AO, so SSAO flips
  // do not count against the blur.
  auto cpuBlurred = reference::bilateralBlurReference(view(g), g.projection, toDouble(gpu.raw), {});
  ASSERT_TRUE(cpuBlurred) << cpuBlurred.error().message;
  const Difference blur = compare(gpu.blurred, *cpuBlurred);
  print("blur", c, blur);
  EXPECT_LE(blur.maxAbs, 1e-3);
  EXPECT_LE(blur.mean, 1.5e-4);

  // The scene must actually be occluded somewhere, or the match proves little.
  double minAo = 1.0;
  for (double v : cpuRaw) minAo = std::min(minAo, v);
  EXPECT_LT(minAo, 0.7) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SsaoMatchesReference,
    ::testing::Values(MatchCase{"box corner", boxCornerScene(), 32, 32},
                      MatchCase{"box on floor", boxOnFloorScene(), 32, 32},
                      MatchCase{"sphere on floor", sphereOnFloorScene(), 32, 32},
                      MatchCase{"box on floor", boxOnFloorScene(), 64, 64},
                      MatchCase{"box corner", boxCornerScene(), 32, 2},
                      MatchCase{"sphere on floor", sphereOnFloorScene(), 64, 8}),
    [](const auto& param) { return "case" + std::to_string(param.index); });

}  // namespace
}  // namespace fovea::test
