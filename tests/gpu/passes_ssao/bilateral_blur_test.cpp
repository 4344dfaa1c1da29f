// The bilateral blur on its own, with raw AO given by the test: no halo
// across depth edges, the 4 × 4 pattern removed on a surface, and the centre
// kept when every neighbour is rejected.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "engine/ao/ssao_kernel.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/ssao_test_harness.hpp"

namespace fovea::test {
namespace {

TEST(BilateralBlur, KeepsDepthEdgesFreeOfHalos) {
  // A box in front of a far wall: raw AO 0.2 on the box, 1 on the wall.
  SyntheticScene s = facingWallScene(6.0);
  s.boxes = {{{-0.6, -0.6, 2.0}, {0.6, 0.6, 3.0}}};
  const SyntheticGBuffer g = rayCast(s, {96, 64});
  std::vector<float> raw(g.depth.size());
  const float boxDepth = g.depth[static_cast<std::size_t>(32 * 96 + 48)];
  for (std::size_t i = 0; i < raw.size(); ++i) raw[i] = g.depth[i] == boxDepth ? 0.2f : 1.0f;
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {}, {}, &raw);
  double worst = 0;
  for (std::size_t i = 0; i < raw.size(); ++i)
    worst = std::max(worst, std::abs(double(ao.blurred[i]) - raw[i]));
  std::printf("depth edge: worst change across the edge %.5f\n", worst);
  // Measured 5e-5: 0.2 stored as R16F (0.19995). No weight across the edge
  // may move a pixel by more than that rounding, one R16F step at 0.2
  // (2^-13 = 1.2e-4), the bound.
  EXPECT_LE(worst, 0x1p-13);
}

TEST(BilateralBlur, RemovesTheNoisePatternOnASurface) {
  // An oblique floor (flat, but at a grazing-ish angle) with raw AO that
  // follows the 4 × 4 rotation tile exactly.
  SyntheticScene s;
  s.eye = {0.0, 1.0, 0.0};
  s.target = {0.0, 0.0, -0.8};  // floor in every pixel (no sky, where nothing is blurred)
  s.planes = {floorPlane};
  const SyntheticGBuffer g = rayCast(s, {96, 64});
  const ao::SsaoNoise noise = ao::ssaoRotationNoise();
  std::vector<float> raw(g.depth.size());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 96; ++x)
      raw[static_cast<std::size_t>(y * 96 + x)] =
          0.6f + 0.3f * noise[static_cast<std::size_t>((y & 3) * 4 + (x & 3))].x;
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {}, {}, &raw);
  auto variance = [](const std::vector<float>& v) {
    double mean = 0, sq = 0;
    int n = 0;
    for (int y = 4; y < 60; ++y)
      for (int x = 4; x < 92; ++x, ++n) mean += v[static_cast<std::size_t>(y * 96 + x)];
    mean /= n;
    for (int y = 4; y < 60; ++y)
      for (int x = 4; x < 92; ++x)
        sq += std::pow(v[static_cast<std::size_t>(y * 96 + x)] - mean, 2);
    return sq / n;
  };
  const double before = variance(raw), after = variance(ao.blurred);
  std::printf("4x4 pattern on an oblique floor: variance %.2e before, %.2e after the blur\n",
              before, after);
  // Every window holds the whole 4 × 4 tile, so the blurred floor is flat up
  // to R16F rounding (measured variance 0): at most one step (2^-11 below 1)
  // apart, a variance ≤ (2^-11)² = 2.4e-7, against 4.5e-2 before.
  EXPECT_LE(after, 0x1p-22);
}

TEST(BilateralBlur, KeepsTheCentreWhenEveryNeighbourIsRejected) {
  // Every pixel of a 4 × 4 tile at a different depth (factors of 1.5 apart),
  // all facing the camera: no neighbour lies near a centre's plane.
  SyntheticGBuffer g = rayCast(facingWallScene(1.0), {32, 32});
  std::vector<float> raw(g.depth.size());
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const auto i = static_cast<std::size_t>(y * 32 + x);
      g.depth[i] = 0.9f / std::pow(1.5f, static_cast<float>((y & 3) * 4 + (x & 3)));
      // Exactly representable in R16F, so the upload does not round it.
      raw[i] = 0.25f + 0.5f * static_cast<float>((x * 7 + y * 3) % 8) / 8.0f;
    }
  // A second case: a lone pixel in the sky.
  g.depth[5 * 32 + 5] = 0.5f;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx)
      if (dx || dy) g.depth[static_cast<std::size_t>((5 + dy) * 32 + 5 + dx)] = 0.0f;
  SsaoHarness harness;
  const AoImages ao = harness.run(g, {}, {}, &raw);
  EXPECT_EQ(ao.blurred, raw);
}

}  // namespace
}  // namespace fovea::test
