#include <cstring>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

using ::testing::HasSubstr;

TEST(Texture2D, UploadReadBackRoundTripsInEveryFormatKind) {
  auto r8 = Texture2D::create("r8", {3, 2, TextureFormat::r8});
  ASSERT_TRUE(r8) << r8.error().message;
  const std::vector<std::byte> bytes = {std::byte{0},   std::byte{1},   std::byte{127},
                                        std::byte{128}, std::byte{254}, std::byte{255}};
  r8->upload(bytes);
  EXPECT_EQ(r8->readBytes(), bytes);

  auto r32f = Texture2D::create("r32f", {2, 2, TextureFormat::r32f});
  ASSERT_TRUE(r32f);
  const float values[] = {-1.5f, 0.0f, 3.25e-7f, 65504.0f};
  r32f->upload(std::as_bytes(std::span(values)));
  EXPECT_THAT(r32f->readFloats(), ::testing::ElementsAreArray(values));

  // Half floats keep 11 significant bits: 0.5 and 1.25 are exact.
  auto rg16f = Texture2D::create("rg16f", {1, 1, TextureFormat::rg16f});
  ASSERT_TRUE(rg16f);
  const float half[] = {0.5f, 1.25f};
  rg16f->upload(std::as_bytes(std::span(half)));
  EXPECT_THAT(rg16f->readFloats(), ::testing::ElementsAre(0.5f, 1.25f));
}

TEST(Texture2D, EmptyOrOversizedIsAClearErrorWithoutGlCalls) {
  const auto before = textureStats().created;
  auto empty = Texture2D::create("gbuffer.depth", {0, 0, TextureFormat::depth32f});
  ASSERT_FALSE(empty);
  EXPECT_THAT(empty.error().message, HasSubstr("texture 'gbuffer.depth': size 0x0 is empty"));
  const int limit = maxTextureSize();
  auto huge = Texture2D::create("huge", {limit + 1, 4, TextureFormat::r8});
  ASSERT_FALSE(huge);
  EXPECT_THAT(huge.error().message, HasSubstr("exceeds GL_MAX_TEXTURE_SIZE"));
  EXPECT_EQ(textureStats().created, before);
}

TEST(Texture2D, MoveTransfersOwnershipAndDestructionFrees) {
  const auto alive = textureStats().alive;
  {
    auto a = Texture2D::create("a", {4, 4, TextureFormat::rgba8});
    ASSERT_TRUE(a);
    Texture2D b = std::move(*a);
    EXPECT_EQ(a->id(), 0u);
    EXPECT_NE(b.id(), 0u);
    EXPECT_EQ(textureStats().alive, alive + 1);
  }
  EXPECT_EQ(textureStats().alive, alive);
}

TEST(Framebuffer, ClearsEachAttachmentAndRejectsMismatchedSizes) {
  auto colour = Texture2D::create("colour", {4, 4, TextureFormat::rgba8});
  auto depth = Texture2D::create("depth", {4, 4, TextureFormat::depth32f});
  auto small = Texture2D::create("small", {2, 2, TextureFormat::rgba8});
  ASSERT_TRUE(colour && depth && small);
  auto fb = Framebuffer::create("fb", {&*colour}, &*depth);
  ASSERT_TRUE(fb) << fb.error().message;
  const float red[] = {1, 0, 0, 1};
  const float zero = 0.0f;
  glClearNamedFramebufferfv(fb->id(), GL_COLOR, 0, red);
  glClearNamedFramebufferfv(fb->id(), GL_DEPTH, 0, &zero);
  auto pixels = colour->readBytes();
  EXPECT_EQ(pixels[0], std::byte{255});
  EXPECT_EQ(pixels[1], std::byte{0});
  EXPECT_EQ(depth->readFloats()[5], 0.0f);

  auto mismatched = Framebuffer::create("bad", {&*colour, &*small}, nullptr);
  ASSERT_FALSE(mismatched);
  EXPECT_THAT(mismatched.error().message, HasSubstr("attachment 'small' is 2x2, expected 4x4"));
  auto depthAsColour = Framebuffer::create("bad2", {&*depth}, nullptr);
  ASSERT_FALSE(depthAsColour);
  EXPECT_THAT(depthAsColour.error().message, HasSubstr("depth texture 'depth'"));
}

TEST(Buffer, UpdateWritesTheRange) {
  const std::uint32_t initial[] = {1, 2, 3, 4};
  Buffer buffer = Buffer::fromSpan<std::uint32_t>("ssbo", initial, /*dynamic=*/true);
  const std::uint32_t patch[] = {20, 30};
  buffer.update(4, std::as_bytes(std::span(patch)));
  std::uint32_t read[4] = {};
  glGetNamedBufferSubData(buffer.id(), 0, sizeof(read), read);
  EXPECT_THAT(read, ::testing::ElementsAre(1u, 20u, 30u, 4u));
}

}  // namespace
}  // namespace fovea::gpu
