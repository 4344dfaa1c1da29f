#include "engine/gpu/program.hpp"

#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {
namespace {

GLenum glStage(ShaderStage stage) {
  switch (stage) {
    case ShaderStage::vertex: return GL_VERTEX_SHADER;
    case ShaderStage::fragment: return GL_FRAGMENT_SHADER;
    case ShaderStage::compute: return GL_COMPUTE_SHADER;
  }
  return GL_NONE;
}

std::string shaderLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

std::string programLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<size_t>(std::max(length, 1)), '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
  return log;
}

// Compiles one stage; the shader object is returned for attaching.
core::Result<GLuint> compileStage(const std::filesystem::path& root, const ShaderProgramDesc& desc,
                                  const std::string& path) {
  auto source = preprocessShader(root, path, desc.defines);
  if (!source) return core::prefixed(source.error(), "shader program '" + desc.name + "': ");
  const GLuint shader = glCreateShader(glStage(source->stage));
  const char* text = source->text.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    const std::string log = mapShaderLog(shaderLog(shader), *source);
    glDeleteShader(shader);
    return core::fail("shader program '", desc.name, "': compiling ", path, " failed (variant ",
                      desc.variantKey(), "):\n", log);
  }
  labelObject(GL_SHADER, shader, desc.name + ":" + path);
  return shader;
}

}  // namespace

core::Result<Program> Program::create(const std::filesystem::path& root,
                                      const ShaderProgramDesc& desc) {
  std::vector<std::string> paths;
  if (!desc.computePath.empty()) {
    if (!desc.vertexPath.empty() || !desc.fragmentPath.empty())
      return core::fail("shader program '", desc.name,
                        "': a compute program cannot also have vertex or fragment stages");
    paths = {desc.computePath};
  } else {
    if (desc.vertexPath.empty() || desc.fragmentPath.empty())
      return core::fail("shader program '", desc.name,
                        "': expected a vertex and a fragment shader, or a compute shader");
    paths = {desc.vertexPath, desc.fragmentPath};
  }

  std::vector<GLuint> shaders;
  auto deleteShaders = [&] {
    for (GLuint shader : shaders) glDeleteShader(shader);
  };
  for (const auto& path : paths) {
    auto shader = compileStage(root, desc, path);
    if (!shader) {
      deleteShaders();
      return std::unexpected(shader.error());
    }
    shaders.push_back(*shader);
  }

  const GLuint name = glCreateProgram();
  Program program(name, desc.name);
  for (GLuint shader : shaders) glAttachShader(name, shader);
  glLinkProgram(name);
  for (GLuint shader : shaders) glDetachShader(name, shader);
  deleteShaders();
  GLint ok = GL_FALSE;
  glGetProgramiv(name, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    return core::fail("shader program '", desc.name, "': link failed (variant ", desc.variantKey(),
                      "):\n", programLog(name));
  labelObject(GL_PROGRAM, name, desc.name);
  return program;
}

GLint Program::uniformLocation(std::string_view uniform) const {
  auto it = locations_.find(uniform);
  if (it != locations_.end()) return it->second;
  const std::string key(uniform);
  const GLint location = glGetUniformLocation(id(), key.c_str());
  locations_.emplace(key, location);
  return location;
}

void Program::set(std::string_view u, int v) const {
  glProgramUniform1i(id(), uniformLocation(u), v);
}
void Program::set(std::string_view u, unsigned v) const {
  glProgramUniform1ui(id(), uniformLocation(u), v);
}
void Program::set(std::string_view u, float v) const {
  glProgramUniform1f(id(), uniformLocation(u), v);
}
void Program::set(std::string_view u, const glm::vec2& v) const {
  glProgramUniform2fv(id(), uniformLocation(u), 1, glm::value_ptr(v));
}
void Program::set(std::string_view u, const glm::vec3& v) const {
  glProgramUniform3fv(id(), uniformLocation(u), 1, glm::value_ptr(v));
}
void Program::set(std::string_view u, const glm::vec4& v) const {
  glProgramUniform4fv(id(), uniformLocation(u), 1, glm::value_ptr(v));
}
void Program::set(std::string_view u, const glm::ivec2& v) const {
  glProgramUniform2iv(id(), uniformLocation(u), 1, glm::value_ptr(v));
}
void Program::set(std::string_view u, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(id(), uniformLocation(u), 1, GL_FALSE, glm::value_ptr(v));
}

void Program::set(std::string_view u, std::span<const float> v) const {
  glProgramUniform1fv(id(), uniformLocation(u), static_cast<GLsizei>(v.size()), v.data());
}
void Program::set(std::string_view u, std::span<const glm::vec3> v) const {
  glProgramUniform3fv(id(), uniformLocation(u), static_cast<GLsizei>(v.size()),
                      glm::value_ptr(v.front()));
}
void Program::set(std::string_view u, std::span<const glm::uvec2> v) const {
  glProgramUniform2uiv(id(), uniformLocation(u), static_cast<GLsizei>(v.size()),
                       glm::value_ptr(v.front()));
}

ShaderLibrary::ShaderLibrary(std::filesystem::path root) : root_(std::move(root)) {}

core::Result<const Program*> ShaderLibrary::program(const ShaderProgramDesc& desc) {
  const std::string key = desc.variantKey();
  if (auto it = programs_.find(key); it != programs_.end()) return it->second.get();
  auto program = Program::create(root_, desc);
  if (!program) return std::unexpected(program.error());
  auto& slot = programs_[key];
  slot = std::make_unique<Program>(std::move(*program));
  return slot.get();
}

std::vector<std::string> ShaderLibrary::compiledVariants() const {
  std::vector<std::string> keys;
  for (const auto& [key, program] : programs_) keys.push_back(key);
  return keys;
}

}  // namespace fovea::gpu
