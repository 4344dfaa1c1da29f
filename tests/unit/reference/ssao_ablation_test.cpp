// The CPU SSAO reference's ablation switches (SsaoAblation, docs/ssao.md
// "Where SSAO's error comes from") on a small synthetic G-buffer: a wall
// facing the camera with a step in it, so pixels beside the step are
// occluded. Each switch moves the result the way its definition says.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::reference {
namespace {

constexpr float nearM = 0.1f;

// 32 × 32 pixels: the left half of the wall 2 m away, the right half 1.7 m.
struct StepWall {
  glm::ivec2 size{32, 32};
  glm::mat4 projection = scene::reversedZInfinitePerspective(1.0471976f, 1.0f, nearM);
  std::vector<float> depth;
  std::vector<glm::vec3> normals;
  StepWall() {
    for (int y = 0; y < size.y; ++y)
      for (int x = 0; x < size.x; ++x) {
        depth.push_back(nearM / (x < size.x / 2 ? 2.0f : 1.7f));
        normals.emplace_back(0.0f, 0.0f, 1.0f);
      }
  }
  GBufferView view() const { return {size, depth, normals}; }
};

std::vector<double> run(const SsaoReferenceSettings& s, std::span<const glm::vec3> kernel) {
  const StepWall wall;
  auto ao = ssaoReference(wall.view(), wall.projection, kernel, ao::ssaoRotationNoise(), s);
  EXPECT_TRUE(ao) << ao.error().message;
  return ao ? *ao : std::vector<double>{};
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

const std::vector<glm::vec3> kernel64 = *ao::ssaoKernel(ao::maxSsaoKernelSize);

TEST(SsaoAblation, SkippingSampleZeroIsTheKernelFromSampleOne) {
  SsaoReferenceSettings skip;
  skip.ablation.firstSample = 1;
  const std::vector<glm::vec3> fromOne(kernel64.begin() + 1, kernel64.begin() + 33);
  EXPECT_EQ(run(skip, kernel64), run({}, fromOne));
  EXPECT_NE(run(skip, kernel64), run({}, kernel64));
}

TEST(SsaoAblation, LessBiasAndNoRangeCheckOnlyDarken) {
  const std::vector<double> today = run({}, kernel64);
  SsaoReferenceSettings noBias, noRange;
  noBias.biasM = noBias.biasDepthFactor = 0.0;
  noRange.ablation.rangeCheck = false;
  const std::vector<double> a = run(noBias, kernel64), b = run(noRange, kernel64);
  for (std::size_t i = 0; i < today.size(); ++i) {
    EXPECT_LE(a[i], today[i]);
    EXPECT_LE(b[i], today[i]);
  }
  EXPECT_LT(mean(a), mean(today));
}

TEST(SsaoAblation, ReDerivedKernelMatchesTheKernelAndLongerSamplesSeeMore) {
  const std::vector<double> today = run({}, kernel64);
  // The kernel's own band re-derived in double: the same samples up to float rounding.
  SsaoReferenceSettings same;
  same.ablation.minElevationZ = ao::ssaoMinElevationZ;
  EXPECT_NEAR(mean(run(same, kernel64)), mean(today), 1e-3);
  // Spread through the volume, samples reach the step from farther away than
  // today's, packed near the centre. All at the radius they overshoot the
  // 0.3 m step where they rise above it: not simply darker, but different.
  SsaoReferenceSettings atRadius, volume, hemisphere;
  atRadius.ablation.length = SsaoSampleLength::radius;
  volume.ablation.length = SsaoSampleLength::uniformVolume;
  hemisphere.ablation.minElevationZ = 0.0;
  EXPECT_NE(run(atRadius, kernel64), today);
  EXPECT_LT(mean(run(volume, kernel64)), mean(today));
  EXPECT_LE(mean(run(hemisphere, kernel64)), mean(today) + 1e-3);
}

TEST(SsaoAblation, TexelCentreDepthEqualsThePlaneOnAFacingWall) {
  SsaoReferenceSettings centre;
  centre.ablation.tangentPlane = false;
  const std::vector<double> a = run(centre, kernel64), b = run({}, kernel64);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1.0 / 32);
}

TEST(SsaoAblation, RejectsAFirstSampleOutsideTheKernel) {
  const StepWall wall;
  SsaoReferenceSettings s;
  s.ablation.firstSample = 1;  // 32 samples from 1 need 33
  const std::vector<glm::vec3> kernel32(kernel64.begin(), kernel64.begin() + 32);
  EXPECT_FALSE(ssaoReference(wall.view(), wall.projection, kernel32, ao::ssaoRotationNoise(), s));
  s.ablation.firstSample = -1;
  EXPECT_FALSE(ssaoReference(wall.view(), wall.projection, kernel64, ao::ssaoRotationNoise(), s));
}

}  // namespace
}  // namespace fovea::reference
