#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/gpu/program.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path brokenRoot = std::filesystem::path(FOVEA_TEST_DATA_DIR) / "shaders";

TEST(Program, CompileErrorCitesTheIncludedFileAndLine) {
  // broken.comp includes include/broken_helper.glsl, whose line 4 uses an
  // undefined name: the message must point there, not at the flattened text.
  ShaderLibrary library(brokenRoot);
  auto program = library.program({"broken", "", "", "broken.comp", {}});
  ASSERT_FALSE(program);
  const std::string& message = program.error().message;
  EXPECT_THAT(message, HasSubstr("shader program 'broken': compiling broken.comp failed"));
  EXPECT_THAT(message, HasSubstr("include/broken_helper.glsl:4"));
  EXPECT_THAT(message, HasSubstr("undefined_symbol_on_line_4"));
}

TEST(Program, LinkErrorIsReported) {
  ShaderLibrary library(brokenRoot);
  auto program = library.program({"bad link", "", "", "bad_link.comp", {}});
  ASSERT_FALSE(program);
  EXPECT_THAT(program.error().message, HasSubstr("shader program 'bad link': link failed"));
}

TEST(Program, MissingFileIsAnErrorNamingIt) {
  ShaderLibrary library;
  auto program = library.program({"ghost", "fullscreen.vert", "no_such_shader.frag", "", {}});
  ASSERT_FALSE(program);
  EXPECT_THAT(program.error().message, HasSubstr("no_such_shader.frag"));
}

TEST(Program, AStageIsMissing) {
  ShaderLibrary library;
  auto program = library.program({"half", "fullscreen.vert", "", "", {}});
  ASSERT_FALSE(program);
  EXPECT_THAT(program.error().message, HasSubstr("expected a vertex and a fragment shader"));
}

TEST(ShaderLibrary, CompilesEachVariantOnceAndOnlyOnRequest) {
  ShaderLibrary library;
  EXPECT_TRUE(library.compiledVariants().empty());
  const ShaderProgramDesc scale3{
      "combine", "fullscreen.vert", "test/combine_pattern.frag", "", {{"SCALE", "3u"}}};
  const ShaderProgramDesc scale5{
      "combine", "fullscreen.vert", "test/combine_pattern.frag", "", {{"SCALE", "5u"}}};
  auto a = library.program(scale3);
  ASSERT_TRUE(a) << a.error().message;
  auto again = library.program(scale3);
  ASSERT_TRUE(again);
  EXPECT_EQ(*a, *again);
  EXPECT_EQ(library.compiledVariants().size(), 1u);
  auto b = library.program(scale5);
  ASSERT_TRUE(b) << b.error().message;
  EXPECT_NE(*a, *b);
  EXPECT_EQ(library.compiledVariants().size(), 2u);
}

}  // namespace
}  // namespace fovea::gpu
