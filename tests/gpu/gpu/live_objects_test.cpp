// The live GL object counts (engine/gpu/live_objects.hpp) follow ownership:
// +1 for each wrapper that makes an object, nothing for a move (construction
// or assignment, into a vector that reallocates), −1 when the owner goes,
// nothing for names a wrapper only borrows. The soak run's check stands on
// these counts; here they are shown to move with every kind, so a kept
// object shows up as a difference.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/live_objects.hpp"
#include "engine/gpu/program.hpp"
#include "engine/gpu/sampler.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/gpu/vertex_array.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

LiveGlObjects plus(LiveGlObjects a, const LiveGlObjects& b) {
  a.textures += b.textures;
  a.buffers += b.buffers;
  a.framebuffers += b.framebuffers;
  a.programs += b.programs;
  a.samplers += b.samplers;
  a.vertexArrays += b.vertexArrays;
  return a;
}

TEST(LiveGlObjects, CountEveryKindAndReturnWhenTheOwnersGo) {
  const LiveGlObjects before = liveGlObjects();
  {
    auto color = Texture2D::create("live.color", {4, 4, TextureFormat::rgba8});
    ASSERT_TRUE(color) << color.error().message;
    const std::array<std::byte, 16> bytes{};
    Buffer buffer("live.buffer", bytes);
    BufferTexture view("live.view", buffer, GL_R32UI);
    auto framebuffer = Framebuffer::create("live.fbo", {&*color}, nullptr);
    ASSERT_TRUE(framebuffer) << framebuffer.error().message;
    Sampler sampler("live.sampler", {});
    VertexArray vertices("live.vao");
    ShaderLibrary shaders;
    auto program = shaders.program({"fill", "fullscreen.vert", "test/fill_pattern.frag", "", {}});
    ASSERT_TRUE(program) << program.error().message;
    EXPECT_EQ(liveGlObjects(), plus(before, {.textures = 2,
                                             .buffers = 1,
                                             .framebuffers = 1,
                                             .programs = 1,
                                             .samplers = 1,
                                             .vertexArrays = 1}));
  }
  EXPECT_EQ(liveGlObjects(), before) << describe(liveGlObjects());
}

TEST(LiveGlObjects, MovesHandOwnershipOverWithoutCounting) {
  const std::int64_t before = liveGlObjects().textures;
  std::vector<Texture2D> kept;
  for (int i = 0; i < 9; ++i) {  // the vector reallocates, moving each texture
    auto texture = Texture2D::create("live.moved", {1, 1, TextureFormat::r8});
    ASSERT_TRUE(texture);
    kept.push_back(std::move(*texture));
  }
  EXPECT_EQ(liveGlObjects().textures, before + 9);
  Texture2D moved = std::move(kept.front());  // construction
  kept.back() = std::move(moved);             // assignment deletes what kept.back() held
  EXPECT_EQ(liveGlObjects().textures, before + 8);
  kept.clear();
  EXPECT_EQ(liveGlObjects().textures, before);
}

TEST(LiveGlObjects, BorrowedAndDefaultNamesAreNotCounted) {
  const LiveGlObjects before = liveGlObjects();
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &name);
  {
    Texture2D borrowed = Texture2D::borrow(name, "live.borrowed", {1, 1, TextureFormat::r8});
    Framebuffer window = Framebuffer::defaultFramebuffer(4, 4);
    EXPECT_EQ(liveGlObjects(), before);
  }
  EXPECT_EQ(liveGlObjects(), before);
  glDeleteTextures(1, &name);
}

}  // namespace
}  // namespace fovea::gpu
