// Ray-traced AO against cases with analytic answers. Cosine-weighted
// directions projected onto the tangent plane are uniform on the unit disk
// (Malley), so the fraction of rays that hit a wall at distance d within
// radius r is the disk segment beyond a = d/r:
//   AO(d) = 1 − (acos a − a√(1 − a²)) / π   for d < r, else 1;
// at the foot of a wall (a = 0) that is ½.
#include "engine/reference/ao_raytrace.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace fovea::reference {
namespace {

struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    positions.insert(positions.end(), {a, b, c, d});
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
};

double wallAo(double d, double r) {
  const double a = d / r;
  if (a >= 1.0) return 1.0;
  return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / std::numbers::pi;
}

AoRaytraceSettings settings(double radius, int rays) {
  AoRaytraceSettings s;
  s.radiusM = radius;
  s.raysPerPixel = rays;
  s.seed = 7;
  s.threads = 2;
  return s;
}

TEST(AoRaytrace, InfinitePlaneIsOpen) {
  Mesh m;
  const float big = 1e4f;
  m.quad({-big, 0, -big}, {big, 0, -big}, {big, 0, big}, {-big, 0, big});
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene) << scene.error().message;
  const std::vector<glm::dvec3> points{{0, 0, 0}, {3, 0, -2}}, normals(2, {0, 1, 0});
  auto ao = raytraceAoAtPoints(*scene, points, normals, settings(1.0, 256));
  ASSERT_TRUE(ao);
  EXPECT_EQ((*ao)[0], 1.0);
  EXPECT_EQ((*ao)[1], 1.0);
}

TEST(AoRaytrace, CornerEdgeIsHalfOccluded) {
  Mesh m;
  const float big = 1e3f;
  m.quad({0, 0, -big}, {big, 0, -big}, {big, 0, big}, {0, 0, big});  // floor, x >= 0
  m.quad({0, 0, -big}, {0, big, -big}, {0, big, big}, {0, 0, big});  // wall x = 0
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene);
  const std::vector<glm::dvec3> points{{1e-6, 0, 0}}, normals{{0, 1, 0}};
  for (double radius : {0.1, 1.0, 10.0}) {
    auto ao = raytraceAoAtPoints(*scene, points, normals, settings(radius, 4096));
    ASSERT_TRUE(ao);
    EXPECT_NEAR((*ao)[0], 0.5, 0.005) << "radius " << radius;
  }
}

TEST(AoRaytrace, ClosedBoxMatchesTheDiskSegment) {
  // A closed 4 m cube, radius 1 m: points on the floor see only the nearest
  // wall (others are ≥ 2 m away).
  Mesh m;
  const float l = 2.0f;
  const glm::vec3 c[8] = {{-l, -l, -l}, {l, -l, -l}, {l, l, -l}, {-l, l, -l},
                          {-l, -l, l},  {l, -l, l},  {l, l, l},  {-l, l, l}};
  m.quad(c[0], c[1], c[5], c[4]);  // floor
  m.quad(c[3], c[2], c[6], c[7]);  // ceiling
  m.quad(c[0], c[3], c[7], c[4]);  // x = -l
  m.quad(c[1], c[2], c[6], c[5]);  // x = +l
  m.quad(c[0], c[1], c[2], c[3]);  // z = -l
  m.quad(c[4], c[5], c[6], c[7]);  // z = +l
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene);
  const double r = 1.0;
  std::vector<glm::dvec3> points, normals;
  const std::vector<double> distances{0.0, 0.1, 0.25, 0.5, 0.75, 0.95, 1.5, 2.0};
  for (double d : distances) {
    points.push_back({-l + d + 1e-5, -l, 0.0});
    normals.push_back({0, 1, 0});
  }
  auto ao = raytraceAoAtPoints(*scene, points, normals, settings(r, 4096));
  ASSERT_TRUE(ao);
  for (std::size_t i = 0; i < distances.size(); ++i)
    EXPECT_NEAR((*ao)[i], wallAo(distances[i], r), 0.006) << "d = " << distances[i];
  EXPECT_EQ(ao->back(), 1.0);  // the floor's centre: nothing within the radius
}

TEST(AoRaytrace, DeterministicForASeedWhateverTheThreads) {
  Mesh m;
  m.quad({0, 0, -5}, {5, 0, -5}, {5, 0, 5}, {0, 0, 5});
  m.quad({0, 0, -5}, {0, 5, -5}, {0, 5, 5}, {0, 0, 5});
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene);
  std::vector<glm::dvec3> points, normals;
  for (int i = 0; i < 600; ++i) {
    points.push_back({0.001 * i, 0, 0});
    normals.push_back({0, 1, 0});
  }
  auto s1 = settings(0.5, 16);
  auto s2 = s1;
  s2.threads = 1;
  auto a = raytraceAoAtPoints(*scene, points, normals, s1);
  auto b = raytraceAoAtPoints(*scene, points, normals, s2);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  s2.seed = 8;
  auto c = raytraceAoAtPoints(*scene, points, normals, s2);
  ASSERT_TRUE(c);
  EXPECT_NE(*a, *c);
}

TEST(AoRaytrace, GBufferPlaneFacingTheCameraIsOpenAndSkyIsOne) {
  // A plane at z = −5 in view space, seen by a reversed-Z camera; the top
  // half of the picture is sky.
  Mesh m;
  m.quad({-100, -100, -5}, {100, -100, -5}, {100, 0, -5}, {-100, 0, -5});
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene);
  const glm::ivec2 size{8, 8};
  const float nearM = 0.1f;
  glm::mat4 projection(0.0f);
  projection[0][0] = projection[1][1] = 1.0f;
  projection[2][3] = -1.0f;
  projection[3][2] = nearM;
  std::vector<float> depth(64, 0.0f);
  std::vector<glm::vec3> normals(64, glm::vec3(0, 0, 1));
  for (int i = 0; i < 32; ++i) depth[i] = nearM / 5.0f;  // bottom rows (GL order)
  auto ao = raytraceAo(*scene, {size, depth, normals}, projection, settings(0.5, 64));
  ASSERT_TRUE(ao) << ao.error().message;
  for (double v : *ao) EXPECT_EQ(v, 1.0);
}

TEST(AoRaytrace, StopsWhenProgressSaysSo) {
  Mesh m;
  m.quad({-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1});
  auto scene = RayScene::build(m.positions, m.indices);
  ASSERT_TRUE(scene);
  std::vector<glm::dvec3> points(200000, glm::dvec3(0.0)), normals(200000, {0, 1, 0});
  auto ao = raytraceAoAtPoints(*scene, points, normals, settings(0.5, 64),
                               [](std::size_t, std::size_t) { return false; });
  EXPECT_FALSE(ao);
}

TEST(AoRaytrace, RejectsBadInput) {
  const std::vector<glm::vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(RayScene::build(p, std::vector<std::uint32_t>{0, 1}));
  EXPECT_FALSE(RayScene::build(p, std::vector<std::uint32_t>{0, 1, 3}));
}

}  // namespace
}  // namespace fovea::reference
