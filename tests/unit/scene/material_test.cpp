// The documented metallic-roughness → Phong mapping, on values worked by hand.
#include <gtest/gtest.h>

#include "engine/scene/material.hpp"

namespace fovea::scene {
namespace {

TEST(Material, DielectricKeepsBaseAsDiffuse) {
  const Material m = phongFromMetallicRoughness({1.0f, 0.5f, 0.25f}, 0.0f, 0.5f);
  EXPECT_FLOAT_EQ(m.diffuseColor.x, 1.0f);
  EXPECT_FLOAT_EQ(m.diffuseColor.y, 0.5f);
  EXPECT_FLOAT_EQ(m.diffuseColor.z, 0.25f);
  EXPECT_FLOAT_EQ(m.specularColor.x, 0.04f);
  // alpha = 0.25, alpha² = 0.0625: 2 / 0.0625 − 2 = 30.
  EXPECT_FLOAT_EQ(m.shininess, 30.0f);
}

TEST(Material, RoughMetalHasNoDiffuseAndTintedSpecular) {
  const Material m = phongFromMetallicRoughness({0.9f, 0.6f, 0.2f}, 1.0f, 1.0f);
  EXPECT_FLOAT_EQ(m.diffuseColor.x, 0.0f);
  EXPECT_FLOAT_EQ(m.specularColor.y, 0.6f);
  // 2/1 − 2 = 0, clamped up to the minimum exponent.
  EXPECT_FLOAT_EQ(m.shininess, minShininess);
}

TEST(Material, HalfMetalMixesAndMirrorClampsShininess) {
  const Material m = phongFromMetallicRoughness({1.0f, 1.0f, 1.0f}, 0.5f, 0.0f);
  EXPECT_FLOAT_EQ(m.diffuseColor.x, 0.5f);
  EXPECT_FLOAT_EQ(m.specularColor.x, 0.52f);  // (0.04 + 1) / 2
  EXPECT_FLOAT_EQ(m.shininess, maxShininess);
}

}  // namespace
}  // namespace fovea::scene
