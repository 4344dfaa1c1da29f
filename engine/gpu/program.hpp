#pragma once
// Linked GLSL programs built from preprocessed sources, with cached uniform
// locations; and the library that compiles each variant once, on first use,
// so a scene compiles only the variants it needs.
#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/handle.hpp"
#include "engine/gpu/shader_source.hpp"

namespace fovea::gpu {

class Program {
 public:
  // Errors cite the original file and line (via #line mapping) and the driver's log.
  static core::Result<Program> create(const std::filesystem::path& root,
                                      const ShaderProgramDesc& desc);

  GLuint id() const { return handle_.get(); }
  const std::string& name() const { return name_; }
  void use() const { glUseProgram(id()); }

  // -1 when the uniform does not exist or was optimised away (setting it is then a no-op).
  GLint uniformLocation(std::string_view uniform) const;
  void set(std::string_view uniform, int value) const;
  void set(std::string_view uniform, unsigned value) const;
  void set(std::string_view uniform, float value) const;
  void set(std::string_view uniform, const glm::vec2& value) const;
  void set(std::string_view uniform, const glm::vec3& value) const;
  void set(std::string_view uniform, const glm::vec4& value) const;
  void set(std::string_view uniform, const glm::ivec2& value) const;
  void set(std::string_view uniform, const glm::mat4& value) const;
  void set(std::string_view uniform, std::span<const float> values) const;  // float array
  void set(std::string_view uniform, std::span<const glm::vec3> values) const;
  void set(std::string_view uniform, std::span<const glm::uvec2> values) const;

 private:
  Program(GLuint name, std::string label) : handle_(name), name_(std::move(label)) {}
  static void destroy(GLuint name) { glDeleteProgram(name); }
  GlHandle<GlObjectKind::program, destroy> handle_;
  std::string name_;
  mutable std::map<std::string, GLint, std::less<>> locations_;
};

class ShaderLibrary {
 public:
  explicit ShaderLibrary(std::filesystem::path root = shaderRoot());
  // The program for this variant, compiled on first request and cached by
  // variant key. A failed compile is not cached, so a fixed file is retried.
  core::Result<const Program*> program(const ShaderProgramDesc& desc);
  std::vector<std::string> compiledVariants() const;
  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  std::map<std::string, std::unique_ptr<Program>> programs_;
};

}  // namespace fovea::gpu
