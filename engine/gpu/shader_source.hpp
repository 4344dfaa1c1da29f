#pragma once
// GLSL source handling without GL: `#include "x.glsl"` resolution from
// shaders/include/ (each file included once per shader, cycles reported),
// `#line` mapping so that a compile error cites the original file and line,
// and variants as sets of `#define`s.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.hpp"

namespace fovea::gpu {

enum class ShaderStage { vertex, fragment, compute };

struct ShaderDefine {
  std::string name;
  std::string value;  // empty: `#define NAME`
  bool operator==(const ShaderDefine&) const = default;
};

// One program variant: the stage sources (paths relative to the shader root)
// and the defines that select the variant. Either vertex + fragment, or compute.
struct ShaderProgramDesc {
  std::string name{};  // what the program is for, e.g. "ssao"
  std::string vertexPath{};
  std::string fragmentPath{};
  std::string computePath{};
  std::vector<ShaderDefine> defines{};

  // Canonical key: paths plus the defines sorted by name. Two descs with the
  // same key are the same compiled program.
  std::string variantKey() const;
};

// A fullscreen pass's program: shaders/fullscreen.vert's covering triangle
// (PassResources::drawFullscreenTriangle) and `fragmentPath`.
ShaderProgramDesc fullscreenProgram(std::string name, std::string fragmentPath,
                                    std::vector<ShaderDefine> defines = {});

// Each file's lines are numbered from sourceNumber × shaderLinesPerSource in
// the `#line` directives, so the line alone names the file. Drivers honour
// #line's line numbers, but Mesa 22 sometimes reports a stale source-string
// number (seen: an error in source 1 printed as "0:4(12)"); mapping by the
// line number works everywhere.
inline constexpr int shaderLinesPerSource = 100000;

struct PreprocessedShader {
  ShaderStage stage;
  std::string path;                      // relative path of the top-level file
  std::string text;                      // what the driver compiles
  std::vector<std::string> sourceNames;  // #line source-string number -> file path
};

ShaderStage shaderStageFromPath(std::string_view path);
const char* shaderStageName(ShaderStage stage);

// The root folder of the GLSL sources: $FOVEA_SHADER_DIR if set, else
// core::dataDir()/shaders (the source tree's in the build tree,
// <prefix>/share/fovea/shaders when installed).
std::filesystem::path shaderRoot();

// Reads `relativePath` under `root`, resolves includes from root/include,
// inserts the defines after `#version` and `#line` directives around every
// included chunk. Errors name the file and line (missing file or include,
// include cycle, no `#version 450` first).
core::Result<PreprocessedShader> preprocessShader(const std::filesystem::path& root,
                                                  const std::string& relativePath,
                                                  const std::vector<ShaderDefine>& defines);

// Rewrites a driver or glslang log so that "N:LINE" / "N(LINE)" locations
// name the original file ("shaders/include/x.glsl:LINE").
std::string mapShaderLog(std::string_view driverLog, const PreprocessedShader& shader);

}  // namespace fovea::gpu
