// Height-field AO (the screen-space limit) on synthetic G-buffers rendered
// from rectangles in closed form: a plane is open, a concave corner matches
// the disk segment (ao_raytrace_test.cpp explains AO(d)), and where nothing
// is hidden from the eye it agrees with ray tracing the same rectangles
// (which shares its rays).
#include "engine/reference/heightfield_ao.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/ao/view_position.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::reference {
namespace {

// Points o + a·u + b·v, a, b ∈ [0, 1], u ⟂ v (world space).
struct Rect {
  glm::dvec3 o, u, v;
};

struct Synthetic {
  glm::ivec2 size;
  glm::mat4 projection;
  glm::dmat4 view;
  std::vector<float> depth;
  std::vector<glm::vec3> normals;
  GBufferView gbuffer() const { return {size, depth, normals}; }
};

// Renders the rectangles seen from `eye` towards `target` (no hidden-surface
// tricks: the nearest hit per pixel centre).
Synthetic render(const std::vector<Rect>& rects, glm::dvec3 eye, glm::dvec3 target,
                 glm::ivec2 size) {
  Synthetic s{size,
              scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 3.0f,
                                                  static_cast<float>(size.x) / size.y, 0.05f),
              glm::lookAt(eye, target, glm::dvec3(0, 1, 0)),
              {},
              {}};
  const auto p = *ao::reversedZProjection(s.projection);
  s.depth.assign(static_cast<std::size_t>(size.x * size.y), 0.0f);
  s.normals.assign(s.depth.size(), glm::vec3(0.0f));
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const glm::dvec3 dir((((x + 0.5) / size.x) * 2.0 - 1.0) / p.xScale,
                           (((y + 0.5) / size.y) * 2.0 - 1.0) / p.yScale, -1.0);
      double best = std::numeric_limits<double>::infinity();
      glm::dvec3 bestNormal(0.0);
      for (const Rect& r : rects) {
        const glm::dvec3 o(s.view * glm::dvec4(r.o, 1.0));
        const glm::dvec3 u(s.view * glm::dvec4(r.u, 0.0)), v(s.view * glm::dvec4(r.v, 0.0));
        glm::dvec3 n = glm::normalize(glm::cross(u, v));
        const double facing = glm::dot(dir, n);
        if (std::abs(facing) < 1e-12) continue;
        const double t = glm::dot(o, n) / facing;  // dir.z = −1: t is the view depth
        if (!(t > 0.0) || t >= best) continue;
        const glm::dvec3 w = t * dir - o;
        const double a = glm::dot(w, u) / glm::dot(u, u), b = glm::dot(w, v) / glm::dot(v, v);
        if (a < 0.0 || a > 1.0 || b < 0.0 || b > 1.0) continue;
        if (facing > 0.0) n = -n;
        best = t;
        bestNormal = n;
      }
      if (!std::isfinite(best)) continue;
      const auto i = static_cast<std::size_t>(y * size.x + x);
      s.depth[i] = static_cast<float>(p.nearM / best);
      s.normals[i] = glm::vec3(bestNormal);
    }
  return s;
}

HeightfieldAoSettings settings(double radius, int rays, int threads = 2) {
  HeightfieldAoSettings s;
  s.radiusM = radius;
  s.raysPerPixel = rays;
  s.seed = 3;
  s.threads = threads;
  return s;
}

double wallAo(double d, double r) {
  const double a = d / r;
  if (a >= 1.0) return 1.0;
  return 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / std::numbers::pi;
}

glm::dvec3 worldPosition(const Synthetic& s, int x, int y) {
  const auto p = *ao::reversedZProjection(s.projection);
  const glm::dvec3 v = ao::viewPositionFromDepth({x, y}, s.size, s.depth[y * s.size.x + x], p);
  return glm::dvec3(glm::inverse(s.view) * glm::dvec4(v, 1.0));
}

TEST(HeightfieldAo, PlanesAreOpenExactly) {
  // A floor seen obliquely to the horizon (the upper rows are sky) and a
  // wall facing the camera.
  const std::vector<Rect> floor{{{-1e3, 0, 1e3}, {2e3, 0, 0}, {0, 0, -2e3}}};
  const Synthetic oblique = render(floor, {0, 1.5, 0}, {0, 0.5, -4}, {48, 32});
  const std::vector<Rect> wall{{{-50, -50, -5}, {100, 0, 0}, {0, 100, 0}}};
  const Synthetic facing = render(wall, {0, 0, 0}, {0, 0, -1}, {32, 24});
  for (const Synthetic* s : {&oblique, &facing}) {
    auto ao = heightfieldAo(s->gbuffer(), s->projection, settings(0.5, 128));
    ASSERT_TRUE(ao) << ao.error().message;
    for (double v : *ao) ASSERT_EQ(v, 1.0);
  }
}

TEST(HeightfieldAo, ConcaveCornerMatchesTheDiskSegment) {
  // Floor y = 0 meets the wall z = −3; the camera sees both well beyond the
  // radius around the floor points tested.
  const std::vector<Rect> corner{{{-50, 0, 5}, {100, 0, 0}, {0, 0, -8}},
                                 {{-50, 0, -3}, {100, 0, 0}, {0, 50, 0}}};
  const Synthetic s = render(corner, {0, 1.2, 0}, {0, 0.2, -3}, {96, 72});
  const double r = 0.5;
  const int rays = 256;
  auto ao = heightfieldAo(s.gbuffer(), s.projection, settings(r, rays));
  ASSERT_TRUE(ao) << ao.error().message;
  int tested = 0;
  double sumError = 0.0;
  for (int y = 0; y < s.size.y; ++y)
    for (int x = 0; x < s.size.x; ++x) {
      const auto i = static_cast<std::size_t>(y * s.size.x + x);
      if (s.depth[i] == 0.0f || s.normals[i].y < 0.5f) continue;  // floor pixels only
      const glm::dvec3 w = worldPosition(s, x, y);
      const double d = w.z + 3.0;
      if (std::abs(w.x) > 1.0 || d < 0.01 || d > 0.7) continue;
      const double expected = wallAo(d, r);
      // Hammersley rays: far below the 1/√R of independent ones.
      EXPECT_NEAR((*ao)[i], expected, 0.5 / std::sqrt(rays)) << "d = " << d;
      sumError += (*ao)[i] - expected;
      ++tested;
    }
  EXPECT_GT(tested, 50);
  EXPECT_LT(std::abs(sumError / tested), 0.005);
}

TEST(HeightfieldAo, AgreesWithRayTracingWhereNothingIsHidden) {
  // The concave corner again, with the floor seen up to the camera: every
  // surface within the radius of a visible point is visible, so the two
  // (which share their rays) differ only by pixel-sized detail at the crease,
  // where a ray leaves the screen (pixels whose radius does not fit on screen
  // are not compared). A convex edge would differ more: each pixel's tangent
  // plane extends over its footprint, a lip of up to one pixel that catches
  // rays passing just in front of the edge (heightfield_ao.hpp).
  const std::vector<Rect> scene{{{-30, 0, 10}, {60, 0, 0}, {0, 0, -13}},
                                {{-30, 0, -3}, {60, 0, 0}, {0, 30, 0}}};
  const Synthetic s = render(scene, {0, 1.2, 0}, {0, 0.2, -3}, {80, 60});
  const double r = 0.5;
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  for (const Rect& rect : scene) {
    const auto base = static_cast<std::uint32_t>(positions.size());
    for (const glm::dvec3& c : {rect.o, rect.o + rect.u, rect.o + rect.u + rect.v, rect.o + rect.v})
      positions.emplace_back(s.view * glm::dvec4(c, 1.0));
    indices.insert(indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  auto rayScene = RayScene::build(positions, indices);
  ASSERT_TRUE(rayScene) << rayScene.error().message;
  auto traced = raytraceAo(*rayScene, s.gbuffer(), s.projection, settings(r, 128));
  auto marched = heightfieldAo(s.gbuffer(), s.projection, settings(r, 128));
  ASSERT_TRUE(traced && marched);
  // Pixels whose whole radius projects inside the screen.
  const auto p = *ao::reversedZProjection(s.projection);
  int compared = 0, occludedPixels = 0;
  double sumAbs = 0.0;
  for (int y = 0; y < s.size.y; ++y)
    for (int x = 0; x < s.size.x; ++x) {
      const auto i = static_cast<std::size_t>(y * s.size.x + x);
      const glm::dvec3 v = ao::viewPositionFromDepth({x, y}, s.size, s.depth[i], p);
      bool inside = true;
      for (int c = 0; c < 8 && inside; ++c) {
        const glm::dvec3 q = v + r * glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
        const glm::dvec4 clip = glm::dmat4(s.projection) * glm::dvec4(q, 1.0);
        inside = clip.w > 0.0 && std::abs(clip.x) < clip.w && std::abs(clip.y) < clip.w;
      }
      if (!inside) continue;
      ++compared;
      occludedPixels += (*traced)[i] < 1.0;
      const double diff = std::abs((*traced)[i] - (*marched)[i]);
      sumAbs += diff;
      EXPECT_LE(diff, 4.0 / 128) << "pixel " << x << ", " << y;
    }
  EXPECT_GT(compared, 500);
  EXPECT_GT(occludedPixels, 50);  // the crease is in the comparison
  EXPECT_LT(sumAbs / compared, 0.002);
}

TEST(HeightfieldAo, APoleFarInFrontDarkensTheWallOnlyWhenSolid) {
  // A pole 1 m in front of a wall, radius 0.5 m: nothing is within reach of
  // any point (ray tracing says 1 everywhere). Rays from the wall beside the
  // pole pass behind it on screen: the solid height field counts them
  // occluded (the halo of screen-space AO), one 0.3 m thick does not.
  const std::vector<Rect> scene{{{-50, -50, -5}, {100, 0, 0}, {0, 100, 0}},
                                {{-0.1, -50, -4}, {0.2, 0, 0}, {0, 100, 0}}};
  const Synthetic s = render(scene, {0, 0, 0}, {0, 0, -1}, {64, 48});
  auto solid = heightfieldAo(s.gbuffer(), s.projection, settings(0.5, 64));
  HeightfieldAoSettings thin = settings(0.5, 64);
  thin.thicknessM = 0.3;
  auto thick = heightfieldAo(s.gbuffer(), s.projection, thin);
  ASSERT_TRUE(solid && thick);
  double darkest = 1.0;
  for (double v : *solid) darkest = std::min(darkest, v);
  EXPECT_LT(darkest, 0.9);
  for (double v : *thick) ASSERT_EQ(v, 1.0);
  // An infinite thickness given explicitly is the default.
  HeightfieldAoSettings infinite = settings(0.5, 64);
  infinite.thicknessM = std::numeric_limits<double>::infinity();
  auto same = heightfieldAo(s.gbuffer(), s.projection, infinite);
  ASSERT_TRUE(same);
  EXPECT_EQ(*same, *solid);
}

TEST(HeightfieldAo, DeterministicWhateverTheThreads) {
  const std::vector<Rect> corner{{{-50, 0, 5}, {100, 0, 0}, {0, 0, -8}},
                                 {{-50, 0, -3}, {100, 0, 0}, {0, 50, 0}}};
  const Synthetic s = render(corner, {0, 1.2, 0}, {0, 0.2, -3}, {40, 30});
  auto a = heightfieldAo(s.gbuffer(), s.projection, settings(0.5, 16, 1));
  auto b = heightfieldAo(s.gbuffer(), s.projection, settings(0.5, 16, 3));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
}

TEST(HeightfieldAo, RejectsBadInput) {
  const Synthetic s = render({}, {0, 0, 0}, {0, 0, -1}, {4, 4});
  auto sky = heightfieldAo(s.gbuffer(), s.projection, settings(0.5, 4));
  ASSERT_TRUE(sky);
  for (double v : *sky) EXPECT_EQ(v, 1.0);
  EXPECT_FALSE(heightfieldAo(s.gbuffer(), s.projection, settings(0.0, 4)));
  EXPECT_FALSE(heightfieldAo(s.gbuffer(), s.projection, settings(0.5, 0)));
  EXPECT_FALSE(heightfieldAo(s.gbuffer(), glm::mat4(1.0f), settings(0.5, 4)));
  HeightfieldAoSettings flat = settings(0.5, 4);
  flat.thicknessM = 0.0;
  EXPECT_FALSE(heightfieldAo(s.gbuffer(), s.projection, flat));
}

}  // namespace
}  // namespace fovea::reference
