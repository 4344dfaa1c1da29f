#pragma once
// GLSL source handling without GL: `#include "x.glsl"` resolution from
// shaders/include/ (each file included once per shader, cycles reported),
// `#line` mapping so that a compile error cites the original file and line,
// and variants as sets of `#define`s.
#include <filesystem>
#include <map>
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

// Where the preprocessor reads shader files. Names are relative to the
// shader root, '/'-separated and lexically normal ("include/x.glsl"); a name
// that leaves the root ("../x", "/etc/x") may be asked about but is never
// used as a shader file.
class ShaderFiles {
 public:
  virtual ~ShaderFiles() = default;
  virtual bool isFile(const std::string& name) const = 0;
  virtual core::Result<std::string> read(const std::string& name) const = 0;
  // How messages show the file (on disk, its path under the root).
  virtual std::string shown(const std::string& name) const = 0;
  // How messages show the root.
  virtual std::string rootShown() const = 0;
};

// The shader root on disk.
class ShaderDirectory final : public ShaderFiles {
 public:
  explicit ShaderDirectory(std::filesystem::path root) : root_(std::move(root)) {}
  bool isFile(const std::string& name) const override;
  core::Result<std::string> read(const std::string& name) const override;
  std::string shown(const std::string& name) const override;
  std::string rootShown() const override { return root_.string(); }

 private:
  std::filesystem::path root_;
};

// Files held in memory, by name (tests, the fuzzer, generated shaders).
class InMemoryShaderFiles final : public ShaderFiles {
 public:
  void add(std::string name, std::string text) { files_[std::move(name)] = std::move(text); }
  bool isFile(const std::string& name) const override { return files_.contains(name); }
  core::Result<std::string> read(const std::string& name) const override;
  std::string shown(const std::string& name) const override { return name; }
  std::string rootShown() const override { return "(memory)"; }

 private:
  std::map<std::string, std::string> files_;
};

// Reads `relativePath` from `files`, resolves includes (the including file's
// folder first, then include/), inserts the defines after `#version` and
// `#line` directives around every included chunk. Errors name the file and
// line (missing file or include, include cycle, no `#version 450` first).
core::Result<PreprocessedShader> preprocessShader(const ShaderFiles& files,
                                                  const std::string& relativePath,
                                                  const std::vector<ShaderDefine>& defines);
// The same with the files under `root` on disk.
core::Result<PreprocessedShader> preprocessShader(const std::filesystem::path& root,
                                                  const std::string& relativePath,
                                                  const std::vector<ShaderDefine>& defines);

// Rewrites a driver or glslang log so that "N:LINE" / "N(LINE)" locations
// name the original file ("shaders/include/x.glsl:LINE").
std::string mapShaderLog(std::string_view driverLog, const PreprocessedShader& shader);

}  // namespace fovea::gpu
