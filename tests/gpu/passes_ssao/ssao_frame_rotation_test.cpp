// SsaoSettings::frameIndex (the per-frame kernel and noise rotation that
// temporal accumulation needs, passes/ssao.hpp) against the CPU reference's
// own rotation (ssao_reference.cpp, written apart from the shader): where N <
// kernelSize frame f matches the reference's frame f; where N == kernelSize
// the output is frame 0's bit for bit, for any f. Tolerances as
// ssao_reference_match_test.cpp (the same fp32-vs-double sample flips).
#include <cstdio>
#include <cstring>

#include <gtest/gtest.h>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/foveation/sample_budget.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

namespace fovea::test {
namespace {

constexpr glm::ivec2 kSize{160, 120};

TEST(SsaoFrameRotation, PeripheralCountsMatchTheReferenceForEveryFrame) {
  const SyntheticGBuffer g = rayCast(boxCornerScene(), kSize);
  SsaoHarness harness;
  passes::SsaoSettings settings;
  settings.kernelSize = 32;
  settings.sampleCount = 6;
  const std::vector<float> frame0 = harness.run(g, settings).raw;
  for (unsigned frame : {1u, 2u, 7u, 1000003u, 4294967295u}) {
    settings.frameIndex = frame;
    const std::vector<float> gpu = harness.run(g, settings).raw;
    ASSERT_EQ(gpu.size(), frame0.size());
    const Difference d = compare(gpu, cpuSsao(g, settings));
    std::printf("frame %10u, 6 of 32: max |gpu-cpu| %.5f, mean %.2e, over 1/255 %.3f%%\n", frame,
                d.maxAbs, d.mean, 100.0 * d.shareOver1Of255);
    EXPECT_LE(d.shareOver1Of255, 4.0 / (kSize.x * kSize.y)) << frame;
    EXPECT_LE(d.mean, 3e-5) << frame;
    // The rotation does change the estimate where anything occludes (an
    // open floor is 1 for every rotation; with 6 samples the AO moves in
    // steps of 1/6, so many pixels keep their count: 40-100 % changed here).
    int changed = 0, occluded = 0;
    for (std::size_t i = 0; i < gpu.size(); ++i)
      if (frame0[i] < 0.99f) {
        ++occluded;
        changed += gpu[i] != frame0[i];
      }
    EXPECT_GT(occluded, 500);
    EXPECT_GT(changed, occluded / 4) << frame;
  }
}

TEST(SsaoFrameRotation, FullCountPixelsAreFrameZerosBitForBit) {
  const SyntheticGBuffer g = rayCast(boxCornerScene(), kSize);
  // A gaze budget with both the white spot (N = 32) and a periphery: 70 px
  // per degree (f_d = 35 cpd), so N falls below 32 beyond about 0.7°.
  const foveation::DisplayGeometry display =
      *foveation::DisplayGeometry::make(24.0, 18.0, 600.0, kSize, kSize);
  passes::SsaoSettings settings;
  settings.budget = foveation::makeSampleBudget(display, {40.0, 60.0}, {});
  std::vector<int> counts(g.depth.size());
  int full = 0;
  for (int y = 0; y < kSize.y; ++y)
    for (int x = 0; x < kSize.x; ++x) {
      const int n = foveation::sampleCountAt(*settings.budget, x, kSize.y - 1 - y);
      counts[static_cast<std::size_t>(y * kSize.x + x)] = n;
      full += n == 32;
    }
  ASSERT_GT(full, 100);
  ASSERT_LT(full, kSize.x * kSize.y - 100);
  SsaoHarness harness;
  const std::vector<float> frame0 = harness.run(g, settings).raw;
  // Uniform full mode: unchanged everywhere.
  passes::SsaoSettings uniform;
  const std::vector<float> full0 = harness.run(g, uniform).raw;
  uniform.frameIndex = 11;
  const std::vector<float> full11 = harness.run(g, uniform).raw;
  ASSERT_EQ(full0.size(), full11.size());
  EXPECT_EQ(std::memcmp(full0.data(), full11.data(), full0.size() * sizeof(float)), 0);

  settings.frameIndex = 5;
  const std::vector<float> gpu = harness.run(g, settings).raw;
  ASSERT_EQ(gpu.size(), frame0.size());
  reference::SsaoReferenceSettings ref = referenceSettings(settings);
  ref.perPixelSampleCount = counts;
  auto cpu = reference::ssaoReference(view(g), g.projection, *ao::ssaoKernel(32),
                                      ao::ssaoRotationNoise(), ref);
  ASSERT_TRUE(cpu) << cpu.error().message;
  const Difference d = compare(gpu, *cpu);
  std::printf("gaze budget, frame 5: %d px at N = 32; max |gpu-cpu| %.5f, mean %.2e\n", full,
              d.maxAbs, d.mean);
  EXPECT_LE(d.shareOver1Of255, 4.0 / (kSize.x * kSize.y));
  EXPECT_LE(d.mean, 3e-5);
  int peripheryChanged = 0;
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    if (counts[i] == 32)
      ASSERT_EQ(std::memcmp(&gpu[i], &frame0[i], sizeof(float)), 0) << "pixel " << i;
    else
      peripheryChanged += gpu[i] != frame0[i];
  }
  EXPECT_GT(peripheryChanged, 0);
}

}  // namespace
}  // namespace fovea::test
