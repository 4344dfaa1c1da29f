// Converged SSAO (engine/reference/converged_ssao.hpp) on a small synthetic
// G-buffer: a wall facing the camera with a step in it, so the pixels along
// the step are occluded.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/ao/ssao_kernel.hpp"
#include "engine/reference/bilateral_blur_reference.hpp"
#include "engine/reference/converged_ssao.hpp"
#include "engine/reference/ssao_reference.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::reference {
namespace {

constexpr float nearM = 0.1f;

// 32 × 32 pixels, 60° field of view: the left half of the wall 2 m away, the
// right half 1.7 m; normals +Z (towards the camera). Depth is reversed-Z,
// near / distance.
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

SsaoReferenceSettings withSamples(int samples) {
  SsaoReferenceSettings s;
  s.sampleCount = samples;
  return s;
}

double rms(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// One 64-sample slice is the blurred reference SSAO with the full kernel.
TEST(ConvergedSsao, OneSliceIsTheBlurredReferenceWithTheFullKernel) {
  const StepWall wall;
  auto kernel = ao::ssaoKernel(ao::maxSsaoKernelSize);
  ASSERT_TRUE(kernel.has_value()) << kernel.error().message;
  auto ssao = ssaoReference(wall.view(), wall.projection, *kernel, ao::ssaoRotationNoise(),
                            withSamples(ao::maxSsaoKernelSize));
  ASSERT_TRUE(ssao.has_value()) << ssao.error().message;
  auto blurred = bilateralBlurReference(wall.view(), wall.projection, *ssao, {});
  ASSERT_TRUE(blurred.has_value()) << blurred.error().message;

  auto converged =
      convergedSsao(wall.view(), wall.projection, withSamples(ao::maxSsaoKernelSize), {}, 1);
  ASSERT_TRUE(converged.has_value()) << converged.error().message;
  EXPECT_EQ(*converged, *blurred);
  // The step occludes: the far half's pixels beside it see less than those at
  // the left edge, on the open wall.
  const auto at = [&](int x, int y) { return (*converged)[static_cast<std::size_t>(y * 32 + x)]; };
  EXPECT_LT(at(15, 16), at(1, 16) - 0.05) << at(15, 16) << " " << at(1, 16);
}

TEST(ConvergedSsao, ThreadsDoNotChangeTheResult) {
  const StepWall wall;
  auto one = convergedSsao(wall.view(), wall.projection, withSamples(256), {}, 1);
  auto four = convergedSsao(wall.view(), wall.projection, withSamples(256), {}, 4);
  ASSERT_TRUE(one.has_value()) << one.error().message;
  ASSERT_TRUE(four.has_value()) << four.error().message;
  EXPECT_EQ(*one, *four);
}

// More samples, less sampling error: against 1024 samples, 512 are closer
// than 64.
TEST(ConvergedSsao, Converges) {
  const StepWall wall;
  auto few = convergedSsao(wall.view(), wall.projection, withSamples(64), {}, 2);
  auto many = convergedSsao(wall.view(), wall.projection, withSamples(512), {}, 2);
  auto most = convergedSsao(wall.view(), wall.projection, withSamples(1024), {}, 2);
  ASSERT_TRUE(few && many && most);
  EXPECT_LT(rms(*many, *most), 0.5 * rms(*few, *most));
}

TEST(ConvergedSsao, SampleCountsThatAreNotWholeSlicesAreErrors) {
  const StepWall wall;
  for (int samples : {0, 32, 100}) {
    auto r = convergedSsao(wall.view(), wall.projection, withSamples(samples), {}, 1);
    ASSERT_FALSE(r.has_value()) << samples;
    EXPECT_THAT(r.error().message, ::testing::HasSubstr("not a multiple of 64"));
  }
  const std::vector<int> counts(32 * 32, 64);
  SsaoReferenceSettings perPixel = withSamples(64);
  perPixel.perPixelSampleCount = counts;
  auto r = convergedSsao(wall.view(), wall.projection, perPixel, {}, 1);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message, ::testing::HasSubstr("one sample count for every pixel"));
}

}  // namespace
}  // namespace fovea::reference
