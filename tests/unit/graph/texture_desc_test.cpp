#include "engine/graph/texture_desc.hpp"

#include <gtest/gtest.h>

namespace fovea::graph {
namespace {

using gpu::TextureFormat;

TEST(TextureDesc, RelativeSizesRoundToNearestAndNeverVanish) {
  // 255 * 0.5 = 127.5 rounds to 128; 3 * 0.25 = 0.75 rounds to 1; 1 * 0.1 would be 0 -> 1.
  EXPECT_EQ(TextureDesc::fractionOfOutput(TextureFormat::r8, 0.5f).resolve({255, 100}),
            (ResolvedTextureDesc{128, 50, TextureFormat::r8}));
  EXPECT_EQ(TextureDesc::fractionOfOutput(TextureFormat::r8, 0.25f).resolve({3, 3}).width, 1);
  EXPECT_EQ(TextureDesc::fractionOfOutput(TextureFormat::r8, 0.1f).resolve({1, 1}).width, 1);
}

TEST(TextureDesc, EmptyOutputOrZeroScaleStaysEmptySoCompileCanReportIt) {
  EXPECT_EQ(TextureDesc::sameAsOutput(TextureFormat::r8).resolve({0, 10}).width, 0);
  EXPECT_EQ(TextureDesc::fractionOfOutput(TextureFormat::r8, 0.0f).resolve({10, 10}).width, 0);
}

TEST(TextureDesc, AbsoluteIgnoresOutputSize) {
  EXPECT_EQ(TextureDesc::absolute(TextureFormat::rgba8, 4, 4).resolve({1920, 1080}),
            (ResolvedTextureDesc{4, 4, TextureFormat::rgba8}));
}

}  // namespace
}  // namespace fovea::graph
