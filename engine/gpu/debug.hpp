#pragma once
// KHR_debug: labels for every object, debug groups around passes, and a
// callback that logs each message with the debug-group path it came from.
// Tests install an error handler so that any GL error fails the test.
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "engine/gpu/gl.hpp"

namespace fovea::gpu {

struct DebugMessage {
  GLenum source;
  GLenum type;
  GLuint id;
  GLenum severity;
  std::string text;
  std::string groupPath;  // "frame/ssao" — the debug groups open when it was raised
  bool isError() const { return type == GL_DEBUG_TYPE_ERROR; }
};

using DebugErrorHandler = std::function<void(const DebugMessage&)>;

// Turns on synchronous debug output with the logging callback. With
// FOVEA_PROVOKE_GL_ERROR=1 in the environment it then makes one invalid
// call, so that a ctest can check that a program fails on a GL error.
void enableDebugOutput();
// Called for every GL_DEBUG_TYPE_ERROR message (after logging). Returns the previous handler.
DebugErrorHandler setDebugErrorHandler(DebugErrorHandler handler);
// Errors seen since start; tests compare before and after.
std::uint64_t debugErrorCount();

// What a program's main returns once its GL work is done: `status` when no
// GL error was raised, else `status` or (when that is 0) 3, after printing to stderr how many there
// were and the first ("fovea: 2 GL errors, the first in [frame/ssao]: ..."). A GL error is a bug in
// the engine, so the programs fail on one as the gpu tests do, and so do the ctests that run them.
int exitStatusAfterGlErrors(std::string_view program, int status);

// glObjectLabel with the length the driver allows.
void labelObject(GLenum identifier, GLuint name, std::string_view label);

// An RAII debug group; nested groups make the path reported with messages.
class DebugGroup {
 public:
  explicit DebugGroup(std::string_view name);
  ~DebugGroup();
  DebugGroup(const DebugGroup&) = delete;
  DebugGroup& operator=(const DebugGroup&) = delete;
};

std::string currentDebugGroupPath();

}  // namespace fovea::gpu
