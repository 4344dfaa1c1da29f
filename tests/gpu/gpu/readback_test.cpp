// Reading textures back in either row order (engine/gpu/readback.hpp).
#include <cstdint>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gpu/readback.hpp"
#include "engine/gpu/texture.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

using ::testing::ElementsAre;

std::vector<std::byte> bytes(std::initializer_list<int> values) {
  std::vector<std::byte> out;
  for (int v : values) out.push_back(static_cast<std::byte>(v));
  return out;
}

TEST(Readback, FlipRowsSwapsTopAndBottom) {
  std::vector<std::byte> pixels = bytes({1, 2, 3, 4, 5, 6});  // 3 rows of 2 bytes
  flipRows(pixels, 2);
  EXPECT_EQ(pixels, bytes({5, 6, 3, 4, 1, 2}));
  std::vector<std::byte> even = bytes({1, 2, 3, 4});  // 2 rows of 2 bytes
  flipRows(even, 2);
  EXPECT_EQ(even, bytes({3, 4, 1, 2}));
}

// Uploads take rows bottom first (GL's order); topFirst gives them reversed.
TEST(Readback, TexturesReadBackInEitherRowOrder) {
  auto r8 = Texture2D::create("r8 3x2", {3, 2, TextureFormat::r8});
  ASSERT_TRUE(r8) << r8.error().message;
  r8->upload(bytes({0, 1, 2, 10, 11, 12}));
  EXPECT_EQ(r8->readBytes(), bytes({0, 1, 2, 10, 11, 12}));
  EXPECT_EQ(r8->readBytes(RowOrder::topFirst), bytes({10, 11, 12, 0, 1, 2}));

  auto r32f = Texture2D::create("r32f 2x3", {2, 3, TextureFormat::r32f});
  ASSERT_TRUE(r32f) << r32f.error().message;
  const std::vector<float> values = {0.0f, 0.5f, 1.0f, 1.5f, 2.0f, 2.5f};
  r32f->upload(std::as_bytes(std::span(values)));
  EXPECT_THAT(r32f->readFloats(RowOrder::topFirst),
              ElementsAre(2.0f, 2.5f, 1.0f, 1.5f, 0.0f, 0.5f));

  auto rgba8 = Texture2D::create("rgba8 1x2", {1, 2, TextureFormat::rgba8});
  ASSERT_TRUE(rgba8) << rgba8.error().message;
  rgba8->upload(bytes({1, 2, 3, 4, 250, 251, 252, 253}));
  EXPECT_THAT(readRgba8(*rgba8, RowOrder::topFirst), ElementsAre(250, 251, 252, 253, 1, 2, 3, 4));
  EXPECT_THAT(readRgba8(*rgba8, RowOrder::bottomFirst),
              ElementsAre(1, 2, 3, 4, 250, 251, 252, 253));
}

}  // namespace
}  // namespace fovea::gpu
