// The horizon-based AO reference (engine/reference/gtao_reference.hpp) on
// synthetic G-buffers ray-cast from analytic scenes (tests/gpu/passes_ssao/
// synthetic_gbuffer.cpp, CPU only), each against a value derived here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "engine/reference/gtao_reference.hpp"
#include "engine/scene/camera.hpp"
#include "tests/gpu/passes_ssao/ssao_scenes.hpp"
#include "tests/gpu/passes_ssao/synthetic_gbuffer.hpp"

namespace fovea::reference {
namespace {

using test::Plane;
using test::rayCast;
using test::SyntheticGBuffer;
using test::SyntheticScene;

constexpr double pi = std::numbers::pi;

GBufferView viewOf(const SyntheticGBuffer& g) { return {g.size, g.depth, g.normals}; }

std::vector<double> gtao(const SyntheticGBuffer& g, const GtaoReferenceSettings& s) {
  auto ao = gtaoReference(viewOf(g), g.projection, s);
  EXPECT_TRUE(ao.has_value()) << ao.error().message;
  return ao ? *ao : std::vector<double>(g.depth.size(), std::numeric_limits<double>::quiet_NaN());
}

void expectFiniteInUnitRange(const std::vector<double>& ao, const char* what) {
  for (std::size_t i = 0; i < ao.size(); ++i) {
    ASSERT_TRUE(std::isfinite(ao[i])) << what << ": pixel " << i;
    ASSERT_GE(ao[i], 0.0) << what << ": pixel " << i;
    ASSERT_LE(ao[i], 1.0) << what << ": pixel " << i;
  }
}

double maxDeviationFromOne(const std::vector<double>& ao) {
  double worst = 0.0;
  for (double a : ao) worst = std::max(worst, std::abs(a - 1.0));
  return worst;
}

double minOf(const std::vector<double>& ao) { return *std::min_element(ao.begin(), ao.end()); }

// Exact float normals: the flat-plane and corner checks need the analytic planes.
SyntheticScene exactScene() {
  SyntheticScene s;
  s.roundNormalsToHalf = false;
  return s;
}

// A frontal plane z = 0, the eye at distance `distanceM`.
SyntheticScene frontalPlane(double distanceM) {
  SyntheticScene s = exactScene();
  s.eye = {0.0, 0.0, distanceM};
  s.target = {0.0, 0.0, 0.0};
  s.planes = {{{0, 0, 0}, {0, 0, 1}}};
  return s;
}

// The floor and two walls of a concave box corner, as the SSAO tests use it.
SyntheticScene boxCorner() {
  SyntheticScene s = exactScene();
  s.eye = {1.0, 1.6, 1.2};
  s.target = {-2.0, 0.3, -2.0};
  s.planes = {{{0, 0, 0}, {0, 1, 0}}, {{0, 0, -2}, {0, 0, 1}}, {{-2, 0, 0}, {1, 0, 0}}};
  return s;
}

GtaoReferenceSettings converged(int slices, int steps, double radiusM) {
  GtaoReferenceSettings s;
  s.radiusM = radiusM;
  s.falloffFraction = 0.0;
  s.thicknessBlend = 0.0;
  s.slices = slices;
  s.stepsPerSide = steps;
  s.jitter = false;
  return s;
}

// The slice integral ∫_{θ₋}^{θ₊} cos(θ − γ)|sin θ| dθ against its
// antiderivative: on θ ≥ 0, cos(θ − γ) sin θ = ½(sin(2θ − γ) + sin γ), so
// ∫_0^{θ₊} = ¼(cos γ − cos(2θ₊ − γ)) + ½θ₊ sin γ; on θ ≤ 0 the sign flips
// and ∫_{θ₋}^0 = ¼(cos γ − cos(2θ₋ − γ)) + ½θ₋ sin γ. Over the whole
// hemisphere of the normal (θ± = γ ± π/2) both add up to cos γ + γ sin γ.
TEST(GtaoReference, SliceIntegralMatchesItsAntiderivative) {
  auto oneSide = [](double theta, double gamma) {
    return 0.25 * (std::cos(gamma) - std::cos(2.0 * theta - gamma)) + 0.5 * theta * std::sin(gamma);
  };
  double worst = 0.0;
  for (int i = 0; i <= 40; ++i) {
    const double gamma = -0.5 * pi + pi * i / 40.0;
    for (int j = 0; j <= 10; ++j)
      for (int k = 0; k <= 10; ++k) {
        const double plus = (gamma + 0.5 * pi) * j / 10.0;
        const double minus = (gamma - 0.5 * pi) * k / 10.0;
        const double expected = oneSide(minus, gamma) + oneSide(plus, gamma);
        worst = std::max(worst, std::abs(gtaoSliceVisibility(minus, plus, gamma) - expected));
      }
    const double open = gtaoSliceVisibility(gamma - 0.5 * pi, gamma + 0.5 * pi, gamma);
    worst = std::max(worst, std::abs(open - (std::cos(gamma) + gamma * std::sin(gamma))));
  }
  std::printf("slice integral: max |quadrature - antiderivative| = %.2e\n", worst);
  EXPECT_LE(worst, 1e-13);
}

// The analytic 90° concave corner. A point P on a floor at distance x from an
// infinite wall standing on it, radius R, hard cut-off, infinitely thick
// surfaces.
//
// Closed form. Cosine-weighted AO is (1/π)∫ unoccluded(ω) (N·ω) dω over the
// hemisphere. Project each direction ω = (u, v, w) (w along N, u towards the
// wall) onto the floor, (u, v): the measure (N·ω)dω/π becomes the uniform
// measure du dv/π on the unit disk (Malley's method, the reason
// cosine-weighted directions are sampled that way). The ray P + tω meets the
// wall at t = x/u (for u > 0), within R iff u ≥ a = x/R, whatever v and w. So
// the occluded share is the area of the disk segment u ≥ a over π:
// AO = 1 − (acos a − a√(1 − a²))/π for a < 1, and 1 for a ≥ 1.
//
// Why the estimator converges to it here. The eye is 1 m above the floor,
// looking at P 5.5 m away, with the wall behind P facing the eye; P is the
// centre pixel of an odd-sized square image, so V is the optical axis and the
// screen directions φ are uniform rotations of the slice plane about V
// (A.x = A.y), and Σℓâ₀ → (1/π)∫ℓâ₀ dφ = 1. Every wall point within R of P
// is no nearer the eye in view depth than P (depth − P's depth ∝ D·x − h·y,
// y ≤ √(R² − x²), and D/h = 5.5 ≥ √(1 − a²)/a for a ≥ 0.18) and no farther
// from the view axis than from P, so it projects within r = R·A.x/|P.z| of P:
// the search sees all of it. In each slice the directions hitting the wall
// within R (u ≥ a) run from the floor up to the wall's highest point within
// R: V has no component along the wall, so a slice's direction rising from
// the floor turns away from the wall (u falls). That is the horizon a hard
// cut-off finds. Samples on either plane lie on it exactly (the texel's plane
// met by the sample's eye ray), except in texels straddling the floor–wall
// edge, low on the wall where the horizon is not.
//
// What is left is the discretisation. The slices' midpoint rule over φ: the
// integrand has square-root edges where the slices stop reaching the wall
// (measured: 32 → 64 slices moves AO by ≤ 2.4e-4). The steps: the horizon is
// the last step within R, up to one step below the wall's top, so AO is too
// high. Steps near the radius are 2(r − 1)/m px apart, ≤ 2/m of the search
// length; the wall, seen nearly face on, spans the search and at most π/2 of
// horizon angle, so a slice's horizon errs by ≲ π/m rad, its visibility by
// that times cos(θ − γ)|sin θ| ≤ 1/2, on the half of the slices (π/2 of φ)
// that face the wall: AO errs by ≲ (1/π)·(π/2)·(π/m)·(1/2) = π/(4m) ≈ 0.8/m
// (measured 0.1/m to 0.2/m). Asserted:
// |error| ≤ 1/m, and the
// error at m = 512 under a third of that at m = 64 (first order in 1/m).
TEST(GtaoReference, ConcaveCornerConvergesToTheClosedForm) {
  const double radius = 2.5, eyeHeight = 1.0, distance = 5.5;
  const glm::ivec2 size(15, 15);
  const std::size_t centre = static_cast<std::size_t>(7 * size.x + 7);
  const int coarseSteps = 64, fineSteps = 512;
  for (double a : {0.2, 0.5, 0.8, 0.95, 1.2}) {
    SyntheticScene s = exactScene();
    s.eye = {0.0, eyeHeight, 0.0};
    s.target = {0.0, 0.0, -distance};
    s.planes = {{{0, 0, 0}, {0, 1, 0}}, {{0, 0, -distance - a * radius}, {0, 0, 1}}};
    const SyntheticGBuffer g = rayCast(s, size);
    const double expected = 1.0 - (std::acos(a) - a * std::sqrt(1.0 - a * a)) / pi;
    const double coarse = gtao(g, converged(16, coarseSteps, radius))[centre];
    if (a >= 1.0) {  // every wall point lies beyond R
      std::printf("corner a = %.2f: AO %.17f\n", a, coarse);
      EXPECT_NEAR(coarse, 1.0, 1e-12);
      continue;
    }
    const double fine = gtao(g, converged(32, fineSteps, radius))[centre];
    std::printf("corner a = %.2f: closed form %.6f, 16 x %d %.6f (%+.2e), 32 x %d %.6f (%+.2e)\n",
                a, expected, coarseSteps, coarse, coarse - expected, fineSteps, fine,
                fine - expected);
    EXPECT_NEAR(fine, expected, 1.0 / fineSteps) << "a = " << a;
    EXPECT_NEAR(coarse, expected, 1.0 / coarseSteps) << "a = " << a;
    EXPECT_LT(3.0 * std::abs(fine - expected), std::abs(coarse - expected)) << "a = " << a;
  }
}

// A plane's samples lie on the plane, so nothing rises above the tangent
// plane: AO = 1. Exactly so (to rounding) for the frontal plane, whose texels
// all hold the same depth. A tilted plane's float depths put each texel's
// point off the plane by up to 2⁻²⁴ of its distance along its ray: a step one
// pixel from P (δ ≈ |P|/20 here, more when tilted) then rises by ε ≲ 1e-6 rad
// above the tangent plane, and the visibility, flat there (its derivative
// cos(θ − γ)|sin θ| vanishes at θ = γ ± π/2), loses only ≈ ε²/2 ≈ 1e-12 per
// slice side. Asserted: 1e-15 frontal, 1e-11 tilted.
TEST(GtaoReference, FlatPlanesAreUnoccludedAtEveryBudget) {
  SyntheticScene tilted = exactScene();
  tilted.eye = {0.0, 0.0, 3.0};
  tilted.target = {0.0, 0.0, 0.0};
  const double tilt = pi / 3.0;  // 60° between the plane's normal and the view axis
  tilted.planes = {{{0, 0, 0}, {0, std::sin(tilt), std::cos(tilt)}}};
  SyntheticScene diagonal = tilted;
  const double h = std::sin(pi / 4.0) / std::sqrt(2.0);
  diagonal.planes = {{{0, 0, 0}, {-h, h, std::cos(pi / 4.0)}}};
  struct Case {
    const char* name;
    SyntheticScene scene;
    double tolerance;
  };
  for (const Case& c :
       {Case{"frontal", frontalPlane(2.0), 1e-15}, Case{"tilted 60 deg", tilted, 1e-11},
        Case{"tilted 45 deg about a diagonal", diagonal, 1e-11}}) {
    const SyntheticGBuffer g = rayCast(c.scene, {32, 24});
    for (int n : {2, 8, 32})
      for (std::uint32_t frame : {0u, 7u}) {
        GtaoReferenceSettings s;
        s.sampleCount = n;
        s.frameIndex = frame;
        const std::vector<double> ao = gtao(g, s);
        const double worst = maxDeviationFromOne(ao);
        if (frame == 0) std::printf("%s plane, N = %d: max |AO - 1| = %.2e\n", c.name, n, worst);
        EXPECT_LE(worst, c.tolerance) << c.name << ", N = " << n << ", frame " << frame;
      }
  }
}

// Near plane 1 mm, a floor 1.7 m below the eye out to 11.6 km (reversed-Z
// depth towards 0, one pixel spanning kilometres), sky above the horizon.
TEST(GtaoReference, GrazingFloorToElevenKilometresAndSkyStayOpen) {
  const glm::ivec2 size(128, 96);
  SyntheticScene s = test::grazingFloorScene(size);
  s.roundNormalsToHalf = false;
  SyntheticGBuffer g = rayCast(s, size);
  double farthest = 0.0;
  int sky = 0;
  for (float d : g.depth) {
    if (d > 0) farthest = std::max(farthest, static_cast<double>(g.projection[3][2]) / d);
    sky += d == 0.0f;
  }
  ASSERT_GT(farthest, 1.1e4);
  ASSERT_GT(sky, 0);
  for (int n : {2, 32}) {
    GtaoReferenceSettings settings;
    settings.sampleCount = n;
    const std::vector<double> ao = gtao(g, settings);
    expectFiniteInUnitRange(ao, "grazing floor");
    for (std::size_t i = 0; i < g.depth.size(); ++i)
      if (g.depth[i] == 0.0f) {
        ASSERT_EQ(ao[i], 1.0) << "sky pixel " << i;
      }
    std::printf("grazing floor to %.0f m, N = %d: min AO %.12f\n", farthest, n, minOf(ao));
    EXPECT_GE(minOf(ao), 1.0 - 1e-9);
  }
}

// Corrupt texels: NaN depth is sky (AO 1); ∞ and > 1 count as depth 1 (the
// near plane); 1e-38 is sky; a NaN or zero normal counts as +Z.
TEST(GtaoReference, NonFiniteDepthIsSkyAndNothingIsNaN) {
  SyntheticScene s = exactScene();
  s.eye = {0.0, 0.0, 0.0};
  s.target = {0.0, 0.0, -1.0};
  s.planes = {{{1.0, 0, 0}, {-1, 0, 0}}, {{-1.0, 0, 0}, {1, 0, 0}}};  // a corridor
  SyntheticGBuffer g = rayCast(s, {48, 32});
  const float nan = std::numeric_limits<float>::quiet_NaN();
  g.depth[100] = nan;
  g.depth[200] = std::numeric_limits<float>::infinity();
  g.depth[300] = 7.0f;
  g.depth[400] = 1e-38f;
  g.depth[500] = -std::numeric_limits<float>::infinity();
  g.normals[600] = glm::vec3(nan);
  g.normals[700] = glm::vec3(0.0f);
  GtaoReferenceSettings settings;
  settings.radiusM = 2.0;
  const std::vector<double> ao = gtao(g, settings);
  expectFiniteInUnitRange(ao, "corrupt texels");
  EXPECT_EQ(ao[100], 1.0);
  EXPECT_EQ(ao[400], 1.0);
  EXPECT_EQ(ao[500], 1.0);
  EXPECT_LT(minOf(ao), 1.0);  // the corridor's walls still occlude
}

// Images smaller than a step: a 1 × 1 image has no neighbour (every side
// ends at once), a 3 × 2 one ends after a pixel or two.
TEST(GtaoReference, ScreenBorderEndsTheSearch) {
  GtaoReferenceSettings big;
  big.radiusM = 100.0;
  for (glm::ivec2 size : {glm::ivec2(1, 1), glm::ivec2(3, 2)}) {
    const std::vector<double> plane = gtao(rayCast(frontalPlane(2.0), size), big);
    EXPECT_LE(maxDeviationFromOne(plane), 1e-12) << size.x << " x " << size.y;
    const std::vector<double> corner = gtao(rayCast(boxCorner(), size), big);
    expectFiniteInUnitRange(corner, "box corner on a tiny image");
  }
  EXPECT_LE(maxDeviationFromOne(gtao(rayCast(boxCorner(), {1, 1}), big)), 1e-12);
}

// A normal facing away from the eye is flipped towards it; the sample's plane
// does not depend on its normal's sign, so negating every normal changes
// nothing, bit for bit.
TEST(GtaoReference, NormalsFacingAwayAreFlipped) {
  SyntheticGBuffer g = rayCast(boxCorner(), {40, 30});
  GtaoReferenceSettings settings;
  const std::vector<double> original = gtao(g, settings);
  for (glm::vec3& n : g.normals) n = -n;
  const std::vector<double> flipped = gtao(g, settings);
  ASSERT_EQ(original.size(), flipped.size());
  for (std::size_t i = 0; i < original.size(); ++i) ASSERT_EQ(original[i], flipped[i]) << i;
  EXPECT_LT(minOf(original), 0.9);

  SyntheticGBuffer away = rayCast(frontalPlane(2.0), {16, 16});
  for (glm::vec3& n : away.normals) n = {0.0f, 0.0f, -1.0f};
  EXPECT_LE(maxDeviationFromOne(gtao(away, settings)), 1e-12);
}

// 1 mm is under a pixel everywhere on this image (r < 1 px: AO exactly 1);
// 100 m reaches past every screen edge.
TEST(GtaoReference, TinyAndHugeRadii) {
  const SyntheticGBuffer g = rayCast(boxCorner(), {40, 30});
  GtaoReferenceSettings s;
  s.radiusM = 0.001;
  const std::vector<double> tiny = gtao(g, s);
  for (double a : tiny) ASSERT_EQ(a, 1.0);
  s.radiusM = 100.0;
  const std::vector<double> huge = gtao(g, s);
  expectFiniteInUnitRange(huge, "radius 100 m");
  std::printf("box corner, radius 100 m: min AO %.4f\n", minOf(huge));
  EXPECT_LT(minOf(huge), 0.9);
}

// A pole one pixel wide, 0.3 m in front of a wall facing the eye. The wall
// beside it is occluded; the thickness blend only lowers horizons (a step
// below the horizon pulls it down, never up), so it can only raise AO; far
// from the pole the wall is a plane again (AO 1).
TEST(GtaoReference, OnePixelPoleInFrontOfAWall) {
  SyntheticScene s = frontalPlane(3.0);
  const glm::ivec2 size(33, 33);
  const double distance = 2.7;
  const double pixel = 2.0 * distance * std::tan(0.5 * s.verticalFovRad) / size.y;
  s.boxes = {{{-0.5 * pixel, -10.0, 0.3}, {0.5 * pixel, 10.0, 0.3 + pixel}}};
  const SyntheticGBuffer g = rayCast(s, size);
  int poleColumns = 0;
  for (int x = 0; x < size.x; ++x) poleColumns += std::abs(g.depth[16 * 33 + x] - g.depth[0]) > 0;
  ASSERT_EQ(poleColumns, 1);

  GtaoReferenceSettings thick;
  thick.radiusM = 0.5;
  GtaoReferenceSettings thin = thick;
  thin.thicknessBlend = 0.5;
  const std::vector<double> aoThick = gtao(g, thick), aoThin = gtao(g, thin);
  expectFiniteInUnitRange(aoThick, "pole, thick");
  expectFiniteInUnitRange(aoThin, "pole, thin");
  const double besideThick = aoThick[16 * 33 + 15], besideThin = aoThin[16 * 33 + 15];
  std::printf("pole: AO beside it %.4f (thick), %.4f (thickness blend 0.5)\n", besideThick,
              besideThin);
  EXPECT_LT(besideThick, 0.99);
  for (std::size_t i = 0; i < aoThick.size(); ++i) ASSERT_GE(aoThin[i], aoThick[i] - 1e-15) << i;
  // The wall 0.5 m is about 6 px here: columns 8 px or more from the pole see only the wall.
  for (int y = 0; y < size.y; ++y)
    for (int x : {0, 1, 2, 3, 4, 5, 6, 7, 8, 24, 25, 26, 27, 28, 29, 30, 31, 32})
      ASSERT_NEAR(aoThick[static_cast<std::size_t>(y * 33 + x)], 1.0, 1e-12) << x << ", " << y;
}

// One slice (N ≤ 8): the ratio of the slice's visible to its unoccluded
// measure, in [0, 1] with no clamp needed; per-pixel budgets equal to the
// uniform count give the same image.
TEST(GtaoReference, OneSliceRatioAndPerPixelBudgets) {
  const SyntheticGBuffer g = rayCast(boxCorner(), {40, 30});
  for (int n : {1, 2, 8}) {
    GtaoReferenceSettings s;
    s.sampleCount = n;
    const std::vector<double> ao = gtao(g, s);
    expectFiniteInUnitRange(ao, "one slice");
    EXPECT_LT(minOf(ao), 0.9) << "N = " << n;
  }
  GtaoReferenceSettings one = converged(1, 64, 0.5);
  expectFiniteInUnitRange(gtao(g, one), "one slice, 64 steps");

  GtaoReferenceSettings uniform;
  uniform.sampleCount = 24;
  const std::vector<int> counts(g.depth.size(), 24);
  GtaoReferenceSettings perPixel;
  perPixel.sampleCount = 3;
  perPixel.perPixelSampleCount = counts;
  EXPECT_EQ(gtao(g, uniform), gtao(g, perPixel));
}

TEST(GtaoReference, BadSettingsAreErrorsNamingTheSetting) {
  const SyntheticGBuffer g = rayCast(frontalPlane(2.0), {4, 4});
  const std::vector<int> wrongSize(3, 8);
  auto errorOf = [&](auto change) {
    GtaoReferenceSettings s;
    change(s);
    auto ao = gtaoReference(viewOf(g), g.projection, s);
    return ao ? std::string("no error") : ao.error().message;
  };
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    std::string message, expected;
  };
  const Case cases[] = {
      {errorOf([](auto& s) { s.radiusM = 0.0; }), "radius"},
      {errorOf([&](auto& s) { s.radiusM = inf; }), "radius"},
      {errorOf([&](auto& s) { s.radiusM = nan; }), "radius"},
      {errorOf([](auto& s) { s.falloffFraction = -0.1; }), "falloff fraction"},
      {errorOf([](auto& s) { s.falloffFraction = 2.5; }), "falloff fraction"},
      {errorOf([&](auto& s) { s.falloffFraction = nan; }), "falloff fraction"},
      {errorOf([](auto& s) { s.thicknessBlend = 1.0; }), "thickness blend"},
      {errorOf([](auto& s) { s.thicknessBlend = -0.5; }), "thickness blend"},
      {errorOf([](auto& s) { s.sampleCount = 0; }), "sample count"},
      {errorOf([](auto& s) { s.sampleCount = 65; }), "sample count"},
      {errorOf([&](auto& s) { s.perPixelSampleCount = wrongSize; }), "per-pixel sample counts"},
      {errorOf([](auto& s) { s.slices = -1; }), "slices"},
      {errorOf([](auto& s) { s.stepsPerSide = -2; }), "steps per side"},
  };
  for (const Case& c : cases) EXPECT_NE(c.message.find(c.expected), std::string::npos) << c.message;

  GBufferView empty;
  EXPECT_FALSE(gtaoReference(empty, g.projection, {}).has_value());
  glm::mat4 notReversed = g.projection;
  notReversed[2][2] = 0.5f;
  EXPECT_FALSE(gtaoReference(viewOf(g), notReversed, {}).has_value());
}

}  // namespace
}  // namespace fovea::reference
