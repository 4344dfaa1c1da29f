#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/log.hpp"
#include "engine/gpu/debug.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

TEST(DebugOutput, AGlErrorIsCaughtWithTheDebugGroupPath) {
  std::vector<std::string> logged;
  auto previousSink = core::setLogSink([&](core::LogLevel level, std::string_view message) {
    if (level == core::LogLevel::error) logged.emplace_back(message);
  });
  const auto before = debugErrorCount();
  {
    test::ExpectGlErrors expect;
    DebugGroup frame("frame");
    DebugGroup pass("ssao");
    glBindTexture(0x1234, 0);  // not a texture target: GL_INVALID_ENUM
    EXPECT_EQ(expect.count(), 1);
  }
  core::setLogSink(previousSink);
  EXPECT_EQ(debugErrorCount(), before + 1);
  ASSERT_EQ(logged.size(), 1u);
  EXPECT_THAT(logged[0], ::testing::HasSubstr("GL error in [frame/ssao]"));
}

TEST(DebugOutput, LabelsAreStoredOnObjects) {
  GLuint texture = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &texture);
  labelObject(GL_TEXTURE, texture, "gbuffer.normal");
  char label[64] = {};
  GLsizei length = 0;
  glGetObjectLabel(GL_TEXTURE, texture, sizeof(label), &length, label);
  EXPECT_STREQ(label, "gbuffer.normal");
  glDeleteTextures(1, &texture);
}

}  // namespace
}  // namespace fovea::gpu
