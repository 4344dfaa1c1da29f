#include "engine/gpu/debug.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "engine/core/log.hpp"

namespace fovea::gpu {
namespace {

std::atomic<std::uint64_t> errorCount{0};
std::string firstError;  // with its debug-group path, for exitStatusAfterGlErrors
DebugErrorHandler errorHandler;
// GL contexts are used from one thread; the group stack follows that thread.
thread_local std::vector<std::string> groupStack;

const char* typeName(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
  }
}

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void*) {
  // Our own push/pop group notifications carry no information.
  if (type == GL_DEBUG_TYPE_PUSH_GROUP || type == GL_DEBUG_TYPE_POP_GROUP) return;
  DebugMessage m{source,
                 type,
                 id,
                 severity,
                 std::string(message, static_cast<size_t>(length)),
                 currentDebugGroupPath()};
  const std::string where = m.groupPath.empty() ? "" : " in [" + m.groupPath + "]";
  // Compile and link failures come back as Results with the mapped log;
  // Mesa also sends them here as "errors", which would be reported twice.
  if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
    core::logDebug("GL shader compiler", where, ": ", m.text);
    return;
  }
  if (m.isError()) {
    if (errorCount++ == 0) firstError = where + ": " + m.text;
    core::logError("GL error", where, ": ", m.text);
    if (errorHandler) errorHandler(m);
  } else if (severity == GL_DEBUG_SEVERITY_HIGH || severity == GL_DEBUG_SEVERITY_MEDIUM) {
    core::logWarning("GL ", typeName(type), where, ": ", m.text);
  } else {
    core::logDebug("GL ", typeName(type), where, ": ", m.text);
  }
}

}  // namespace

void enableDebugOutput() {
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  const char* provoke = std::getenv("FOVEA_PROVOKE_GL_ERROR");
  if (provoke && std::string_view(provoke) == "1") {
    const DebugGroup group("FOVEA_PROVOKE_GL_ERROR");
    glBindTexture(GL_TEXTURE_2D, 0xFFFFFFFFu);  // not a name glCreateTextures gave: invalid
  }
}

DebugErrorHandler setDebugErrorHandler(DebugErrorHandler handler) {
  auto previous = std::move(errorHandler);
  errorHandler = std::move(handler);
  return previous;
}

std::uint64_t debugErrorCount() { return errorCount; }

int exitStatusAfterGlErrors(std::string_view program, int status) {
  const std::uint64_t errors = errorCount;
  if (errors == 0) return status;
  std::fprintf(stderr, "%.*s: %llu GL error%s, the first%s\n", static_cast<int>(program.size()),
               program.data(), static_cast<unsigned long long>(errors), errors == 1 ? "" : "s",
               firstError.c_str());
  return status != 0 ? status : 3;
}

void labelObject(GLenum identifier, GLuint name, std::string_view label) {
  static const GLint maxLength = [] {
    GLint value = 0;
    glGetIntegerv(GL_MAX_LABEL_LENGTH, &value);
    return value;
  }();
  const auto length = std::min<GLint>(static_cast<GLint>(label.size()), maxLength - 1);
  glObjectLabel(identifier, name, length, label.data());
}

DebugGroup::DebugGroup(std::string_view name) {
  groupStack.emplace_back(name);
  glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, static_cast<GLsizei>(name.size()), name.data());
}

DebugGroup::~DebugGroup() {
  glPopDebugGroup();
  groupStack.pop_back();
}

std::string currentDebugGroupPath() {
  std::string path;
  for (const auto& group : groupStack) path += (path.empty() ? "" : "/") + group;
  return path;
}

}  // namespace fovea::gpu
