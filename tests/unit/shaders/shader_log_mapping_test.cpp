// mapShaderLog on hand-written logs in the three formats, and once end to end
// on a real glslang log of a preprocessed shader.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>
#include <array>
#include <cstdio>
#include <fstream>

#include "engine/gpu/shader_source.hpp"

namespace fovea::gpu {
namespace {

using ::testing::HasSubstr;

PreprocessedShader twoFileShader() {
  PreprocessedShader shader{};
  shader.stage = ShaderStage::fragment;
  shader.path = "ssao.frag";
  shader.sourceNames = {"ssao.frag", "include/common.glsl"};
  return shader;
}

TEST(ShaderLogMapping, MesaLocations) {
  const std::string log =
      "0:12(5): error: `foo' undeclared\n"
      "1:100003(10): warning: unused variable\n"
      // Mesa 22 can print a stale source number; the line number decides.
      "0:100004(1): error: stale source number\n";
  EXPECT_EQ(mapShaderLog(log, twoFileShader()),
            "shaders/ssao.frag:12(5): error: `foo' undeclared\n"
            "shaders/include/common.glsl:3(10): warning: unused variable\n"
            "shaders/include/common.glsl:4(1): error: stale source number\n");
}

TEST(ShaderLogMapping, NvidiaLocations) {
  const std::string log =
      "1(100007) : error C1008: undefined variable \"x\"\n"
      "0(2) : warning C7050: \"y\" might be used before being initialized\n";
  EXPECT_EQ(mapShaderLog(log, twoFileShader()),
            "shaders/include/common.glsl:7 : error C1008: undefined variable \"x\"\n"
            "shaders/ssao.frag:2 : warning C7050: \"y\" might be used before being initialized\n");
}

TEST(ShaderLogMapping, GlslangLocationsKeepSeverityAndSummaryLines) {
  const std::string log =
      "ssao.frag\n"
      "ERROR: 1:100004: 'x' : undeclared identifier \n"
      "WARNING: 0:9: 'y' : unused\n"
      "ERROR: 1 compilation errors.  No code generated.";
  EXPECT_EQ(mapShaderLog(log, twoFileShader()),
            "ssao.frag\n"
            "ERROR: shaders/include/common.glsl:4: 'x' : undeclared identifier \n"
            "WARNING: shaders/ssao.frag:9: 'y' : unused\n"
            "ERROR: 1 compilation errors.  No code generated.");
}

TEST(ShaderLogMapping, UnknownSourceNumbersAndOtherLinesAreKept) {
  const std::string log =
      "7:700012(5): error: from nowhere\n"
      "3(300001) : error C0000: also nowhere\n"
      "link failed\n";
  EXPECT_EQ(mapShaderLog(log, twoFileShader()), log);
}

// glslang's own log of a preprocessed shader: stdout and stderr together,
// and whether it accepted the shader.
struct GlslangRun {
  std::string log;
  bool accepted = false;
};
GlslangRun runGlslang(const PreprocessedShader& shader) {
  const auto file = std::filesystem::temp_directory_path() /
                    ("fovea_line_mapping_" + std::to_string(::getpid()) + ".frag");
  std::ofstream(file) << shader.text;
  const std::string command =
      std::string(FOVEA_GLSLANG_VALIDATOR) + " '" + file.string() + "' 2>&1";
  GlslangRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.log += buffer.data();
  run.accepted = ::pclose(pipe) == 0;
  std::filesystem::remove(file);
  return run;
}

// Deliberate errors at known places (marker.glsl line 5, line_mapping.frag
// line 8, counted by hand) must, once glslang's log is mapped, cite those
// files and lines. glslang stops at the first error inside a function, so
// the second run defines the first marker away to reach the second.
TEST(ShaderLogMapping, GlslangReportOfPreprocessedShaderCitesOriginalLines) {
  const auto root = std::filesystem::path(FOVEA_SOURCE_DIR) / "tests/unit/shaders/data";
  auto withIncludeError = preprocessShader(root, "line_mapping.frag", {});
  ASSERT_TRUE(withIncludeError) << withIncludeError.error().message;
  auto first = runGlslang(*withIncludeError);
  EXPECT_FALSE(first.accepted) << first.log;
  EXPECT_THAT(mapShaderLog(first.log, *withIncludeError),
              HasSubstr("ERROR: shaders/include/nested/marker.glsl:5: "
                        "'ERROR_MARKER_IN_INCLUDE' : undeclared identifier"))
      << first.log;

  auto withMainError =
      preprocessShader(root, "line_mapping.frag", {{"ERROR_MARKER_IN_INCLUDE", "1.0"}});
  ASSERT_TRUE(withMainError) << withMainError.error().message;
  auto second = runGlslang(*withMainError);
  EXPECT_FALSE(second.accepted) << second.log;
  EXPECT_THAT(mapShaderLog(second.log, *withMainError),
              HasSubstr("ERROR: shaders/line_mapping.frag:8: 'ERROR_MARKER_IN_MAIN' : "
                        "undeclared identifier"))
      << second.log;
}

}  // namespace
}  // namespace fovea::gpu
