// preprocessShader on the files under data/ (the test's shader root). The
// expected texts and line numbers were worked out by hand from those files.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/core/file.hpp"
#include "engine/gpu/shader_source.hpp"
#include "tests/unit/shaders/glsl_line_counter.hpp"

namespace fovea::gpu {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// Spelled from the source root: FOVEA_TEST_DATA_DIR currently points at
// tests/data (fovea_add_gtest uses CMAKE_CURRENT_FUNCTION_LIST_DIR).
const std::filesystem::path kRoot =
    std::filesystem::path(FOVEA_SOURCE_DIR) / "tests/unit/shaders/data";

PreprocessedShader preprocessed(const std::string& path, std::vector<ShaderDefine> defines = {}) {
  auto shader = preprocessShader(kRoot, path, defines);
  EXPECT_TRUE(shader) << shader.error().message;
  return shader.value_or(PreprocessedShader{});
}

std::string errorOf(const std::string& path, std::vector<ShaderDefine> defines = {}) {
  auto shader = preprocessShader(kRoot, path, defines);
  EXPECT_FALSE(shader) << path << " should not preprocess";
  return shader ? std::string() : shader.error().message;
}

TEST(ShaderPreprocess, PlainShaderGetsALineDirectiveAfterVersion) {
  auto shader = preprocessed("simple.frag");
  EXPECT_EQ(shader.stage, ShaderStage::fragment);
  EXPECT_EQ(shader.path, "simple.frag");
  EXPECT_EQ(shader.text,
            "#version 450 core\n"
            "#line 2 0\n"
            "layout(location = 0) out vec4 color;\n"
            "void main() { color = vec4(1.0); }\n");
  EXPECT_THAT(shader.sourceNames, ElementsAre("simple.frag"));
}

TEST(ShaderPreprocess, CommentsBeforeVersionAreDroppedAndLinesStillMatch) {
  auto shader = preprocessed("comments_before_version.vert");
  EXPECT_EQ(shader.stage, ShaderStage::vertex);
  // #version is on line 5 of the file, so the next line is line 6.
  EXPECT_EQ(shader.text,
            "#version 450\n"
            "#line 6 0\n"
            "void main() { gl_Position = vec4(0.0); }\n");
}

TEST(ShaderPreprocess, DiamondIncludeExpandsTheSharedFileOnce) {
  auto shader = preprocessed("diamond.frag");
  EXPECT_EQ(shader.text,
            "#version 450 core\n"
            "#line 2 0\n"
            "#line 100001 1\n"
            "#line 200001 2\n"
            "// base: included by both left.glsl and right.glsl (the diamond's bottom)\n"
            "float baseValue() { return 1.0; }\n"
            "#line 100002 1\n"
            "float leftValue() { return baseValue(); }\n"
            "#line 3 0\n"
            "#line 300001 3\n"
            "// already included: include/base.glsl\n"
            "float rightValue() { return baseValue() * 2.0; }\n"
            "#line 4 0\n"
            "layout(location = 0) out vec4 color;\n"
            "void main() { color = vec4(leftValue() + rightValue()); }\n");
  EXPECT_THAT(shader.sourceNames, ElementsAre("diamond.frag", "include/left.glsl",
                                              "include/base.glsl", "include/right.glsl"));
}

TEST(ShaderPreprocess, NestedFolderIncludesItsSiblingRelatively) {
  auto shader = preprocessed("nested.frag");
  EXPECT_THAT(shader.sourceNames, ElementsAre("nested.frag", "include/nested/deep.glsl",
                                              "include/nested/sibling.glsl"));
  EXPECT_THAT(shader.text, HasSubstr("float siblingValue() { return 3.0; }\n"));
  EXPECT_THAT(shader.text, HasSubstr("float deepValue()"));
}

TEST(ShaderPreprocess, IncludingFilesFolderIsSearchedBeforeIncludeFolder) {
  auto shader = preprocessed("local/local_first.frag");
  EXPECT_THAT(shader.sourceNames, ElementsAre("local/local_first.frag", "local/helper.glsl"));
  EXPECT_THAT(shader.text, HasSubstr("helperFromLocalFolder"));
  EXPECT_THAT(shader.text, ::testing::Not(HasSubstr("helperFromIncludeFolder")));
}

TEST(ShaderPreprocess, IncludesInsideCommentsAreIgnored) {
  auto shader = preprocessed("commented_include.frag");
  EXPECT_THAT(shader.sourceNames, ElementsAre("commented_include.frag"));
}

TEST(ShaderPreprocess, MarkerLinesMapBackToTheirFileAndLine) {
  auto shader = preprocessed("line_mapping.frag");
  // marker.glsl line 5, reached through two levels of includes and after an
  // already-included base.glsl on its line 2.
  auto inInclude =
      testing::originOfLineContaining(shader.text, shader.sourceNames, "ERROR_MARKER_IN_INCLUDE");
  ASSERT_TRUE(inInclude);
  EXPECT_EQ(inInclude->file, "include/nested/marker.glsl");
  EXPECT_EQ(inInclude->line, 5);
  // line_mapping.frag line 8, after three includes (one of them skipped).
  auto inMain =
      testing::originOfLineContaining(shader.text, shader.sourceNames, "ERROR_MARKER_IN_MAIN");
  ASSERT_TRUE(inMain);
  EXPECT_EQ(inMain->file, "line_mapping.frag");
  EXPECT_EQ(inMain->line, 8);
  auto layout = testing::originOfLineContaining(shader.text, shader.sourceNames, "layout(");
  ASSERT_TRUE(layout);
  EXPECT_EQ(layout->line, 6);
}

TEST(ShaderPreprocess, DefinesFollowVersionSortedByName) {
  auto shader = preprocessed("simple.frag", {{"KERNEL_SIZE", "32"}, {"A_FIRST", ""}});
  EXPECT_EQ(shader.text,
            "#version 450 core\n"
            "#define A_FIRST\n"
            "#define KERNEL_SIZE 32\n"
            "#line 2 0\n"
            "layout(location = 0) out vec4 color;\n"
            "void main() { color = vec4(1.0); }\n");
}

TEST(ShaderPreprocess, DuplicateDefineIsAnError) {
  auto message = errorOf("simple.frag", {{"N", "1"}, {"M", ""}, {"N", "2"}});
  EXPECT_THAT(message, HasSubstr("simple.frag"));
  EXPECT_THAT(message, HasSubstr("define N is given twice"));
}

TEST(ShaderPreprocess, DefineNameMustBeAnIdentifier) {
  EXPECT_THAT(errorOf("simple.frag", {{"2FAST", ""}}),
              HasSubstr("\"2FAST\" is not a GLSL identifier"));
}

TEST(ShaderPreprocess, IncludeCycleNamesTheChain) {
  auto message = errorOf("errors/cycle.frag");
  EXPECT_THAT(message, HasSubstr("include/cycle_b.glsl:1: include cycle: errors/cycle.frag -> "
                                 "include/cycle_a.glsl -> include/cycle_b.glsl -> "
                                 "include/cycle_a.glsl"));
}

TEST(ShaderPreprocess, MissingIncludeNamesFileLineAndSearchedPaths) {
  auto message = errorOf("errors/missing_include.frag");
  EXPECT_THAT(message,
              HasSubstr("errors/missing_include.frag:3: cannot find include \"no_such_file.glsl\" "
                        "(searched "));
  EXPECT_THAT(message, HasSubstr((kRoot / "errors/no_such_file.glsl").string()));
  EXPECT_THAT(message, HasSubstr((kRoot / "include/no_such_file.glsl").string()));
}

TEST(ShaderPreprocess, MissingFileNamesThePath) {
  auto message = errorOf("does_not_exist.frag");
  EXPECT_THAT(message, HasSubstr("does_not_exist.frag"));
  EXPECT_THAT(message, HasSubstr("not found"));
}

TEST(ShaderPreprocess, MissingVersionNamesTheFirstCodeLine) {
  auto message = errorOf("errors/no_version.frag");
  EXPECT_THAT(message, HasSubstr("errors/no_version.frag:3: expected \"#version 450\""));
  EXPECT_THAT(message, HasSubstr("found \"layout(location = 0) out vec4 color;\""));
}

TEST(ShaderPreprocess, OtherVersionIsAnError) {
  EXPECT_THAT(errorOf("errors/old_version.frag"),
              HasSubstr("errors/old_version.frag:1: expected \"#version 450\""));
}

TEST(ShaderPreprocess, AngleBracketIncludeIsAnError) {
  EXPECT_THAT(errorOf("errors/angle_include.frag"),
              HasSubstr("errors/angle_include.frag:2: expected #include \"name.glsl\", found "
                        "#include <base.glsl>"));
}

TEST(ShaderPreprocess, VersionInsideAnIncludeIsAnError) {
  EXPECT_THAT(errorOf("errors/include_with_version.frag"),
              HasSubstr("include/has_version.glsl:1: found a second #version"));
}

TEST(ShaderPreprocess, UnterminatedCommentInAnIncludeIsAnError) {
  EXPECT_THAT(errorOf("errors/unterminated_comment.frag"),
              HasSubstr("include/open_comment.glsl:2: found the end of the file inside a /* "
                        "comment"));
}

TEST(ShaderPreprocess, UnknownExtensionIsAnError) {
  EXPECT_THAT(errorOf("include/base.glsl"), HasSubstr("unknown shader stage"));
}

TEST(ShaderPreprocess, PathOutsideTheRootIsAnError) {
  EXPECT_THAT(errorOf("../outside.frag"), HasSubstr("expected a path relative to the shader root"));
}

TEST(ShaderVariantKey, PathsThenDefinesSortedByName) {
  ShaderProgramDesc desc{
      "ssao", "fullscreen.vert", "ssao.frag", "", {{"SAMPLES", "32"}, {"BLUR", ""}}};
  EXPECT_EQ(desc.variantKey(), "fullscreen.vert+ssao.frag|BLUR|SAMPLES=32");
  ShaderProgramDesc reordered = desc;
  reordered.defines = {{"BLUR", ""}, {"SAMPLES", "32"}};
  EXPECT_EQ(reordered.variantKey(), desc.variantKey());
  ShaderProgramDesc other = desc;
  other.defines[0].value = "16";
  EXPECT_NE(other.variantKey(), desc.variantKey());
  ShaderProgramDesc compute{"blur", "", "", "blur.comp", {{"RADIUS", "4"}}};
  EXPECT_EQ(compute.variantKey(), "blur.comp|RADIUS=4");
}

TEST(ShaderStageNames, FromExtensionAndBack) {
  EXPECT_EQ(shaderStageFromPath("a/b.vert"), ShaderStage::vertex);
  EXPECT_EQ(shaderStageFromPath("b.frag"), ShaderStage::fragment);
  EXPECT_EQ(shaderStageFromPath("c.comp"), ShaderStage::compute);
  EXPECT_STREQ(shaderStageName(ShaderStage::vertex), "vert");
  EXPECT_STREQ(shaderStageName(ShaderStage::fragment), "frag");
  EXPECT_STREQ(shaderStageName(ShaderStage::compute), "comp");
}

TEST(ShaderRoot, EnvironmentOverridesTheCompiledInFolder) {
  ::setenv("FOVEA_SHADER_DIR", "/tmp/fovea-shaders-test", 1);
  EXPECT_EQ(shaderRoot(), std::filesystem::path("/tmp/fovea-shaders-test"));
  ::unsetenv("FOVEA_SHADER_DIR");
  EXPECT_EQ(shaderRoot(), std::filesystem::path(FOVEA_SOURCE_DIR) / "shaders");
}

}  // namespace
}  // namespace fovea::gpu

namespace fovea::gpu {
namespace {

TEST(ShaderPreprocessInMemory, SameTextAsTheFilesOnDisk) {
  // diamond.frag and its three includes, copied into memory under their names.
  InMemoryShaderFiles files;
  for (const char* name :
       {"diamond.frag", "include/left.glsl", "include/base.glsl", "include/right.glsl"}) {
    auto text = core::readTextFile(kRoot / name);
    ASSERT_TRUE(text) << text.error().message;
    files.add(name, *text);
  }
  auto fromMemory = preprocessShader(files, "diamond.frag", {{"N", "4"}});
  ASSERT_TRUE(fromMemory) << fromMemory.error().message;
  const PreprocessedShader fromDisk = preprocessed("diamond.frag", {{"N", "4"}});
  EXPECT_EQ(fromMemory->text, fromDisk.text);
  EXPECT_EQ(fromMemory->sourceNames, fromDisk.sourceNames);
}

TEST(ShaderPreprocessInMemory, MissingIncludeNamesBothPlacesSearched) {
  InMemoryShaderFiles files;
  files.add("a/main.frag", "#version 450\n#include \"gone.glsl\"\n");
  auto shader = preprocessShader(files, "a/main.frag", {});
  ASSERT_FALSE(shader);
  EXPECT_THAT(shader.error().message,
              HasSubstr("a/main.frag:2: cannot find include \"gone.glsl\" (searched a/gone.glsl, "
                        "include/gone.glsl)"));
}

TEST(ShaderPreprocessInMemory, IncludeLeavingTheRootIsRefused) {
  InMemoryShaderFiles files;
  files.add("main.frag", "#version 450\n#include \"../outside.glsl\"\n");
  files.add("../outside.glsl", "float x;\n");
  auto shader = preprocessShader(files, "main.frag", {});
  ASSERT_FALSE(shader);
  EXPECT_THAT(shader.error().message,
              HasSubstr("include \"../outside.glsl\" resolves to ../outside.glsl, expected a file "
                        "inside the shader root (memory)"));
}

}  // namespace
}  // namespace fovea::gpu
