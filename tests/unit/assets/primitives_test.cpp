// Closed primitives against volumes worked out by hand.
#include "tools/assets/primitives.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace fovea::assets {
namespace {

constexpr double kPi = std::numbers::pi;

double weldedVolume(const TriangleList& list) {
  auto solid = weldSolid(list, "test");
  EXPECT_TRUE(solid) << solid.error().message;
  return solid ? signedVolume(*solid) : 0.0;
}

TEST(Primitives, BoxVolumeIsWidthTimesHeightTimesDepth) {
  TriangleList box;
  addBox(box, {1, 2, 3}, {3, 3, 7});
  EXPECT_NEAR(weldedVolume(box), 2.0 * 1.0 * 4.0, 1e-12);
}

TEST(Primitives, LatheCylinderIsARegularPrism) {
  // n-gon of circumradius r: area n/2 r^2 sin(2 pi / n).
  const int n = 24;
  const double r = 0.5, h = 2.0;
  TriangleList cylinder;
  addLathe(cylinder, {{0, 0}, {r, 0}, {r, h}, {0, h}}, {4, 0, -2}, n);
  EXPECT_NEAR(weldedVolume(cylinder), n / 2.0 * r * r * std::sin(2 * kPi / n) * h, 1e-9);
}

TEST(Primitives, HalfAnnulusPrismIsTheVaultSection) {
  // n segments over half a circle: (n/2)(r1^2 - r0^2) sin(pi / n) per metre.
  const int n = 32;
  TriangleList vault;
  ProfileFrame frame;
  addPrism(vault, halfAnnulusProfile(3.0, 3.5, n), frame, {0, 0, -10});
  EXPECT_NEAR(weldedVolume(vault), n / 2.0 * (3.5 * 3.5 - 9.0) * std::sin(kPi / n) * 10.0, 1e-8);
}

TEST(Primitives, ArchedNotchRemovesAHalfDisc) {
  // 4 x 3 block less a half 16-gon of radius 1: 12 - 8 sin(pi / 16)... per
  // segment the half polygon has area r^2 sin(pi/n) / 2.
  const int n = 16;
  TriangleList wall;
  ProfileFrame frame;
  addPrism(wall, archedNotchProfile(0, 4, 0, 3, 2, 1, n), frame, {0, 0, 0.5});
  EXPECT_NEAR(weldedVolume(wall), (12.0 - n * 0.5 * std::sin(kPi / n)) * 0.5, 1e-9);
}

TEST(Primitives, OpenSurfaceIsRefused) {
  TriangleList open;
  open.addQuad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  auto solid = weldSolid(open, "sheet");
  ASSERT_FALSE(solid);
  EXPECT_NE(solid.error().message.find("solid 'sheet'"), std::string::npos);
}

}  // namespace
}  // namespace fovea::assets
