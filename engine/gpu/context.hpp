#pragma once
// One interface over the two ways fovea gets an OpenGL 4.5 core context:
// headless EGL (tests, CI, `fovea render`) and a GLFW window (the game).
#include <string>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"

namespace fovea::gpu {

struct ContextInfo {
  std::string platform;   // e.g. "EGL surfaceless (Mesa)", "GLFW X11"
  std::string eglVendor;  // empty for GLFW
  std::string vendor;     // GL_VENDOR
  std::string renderer;   // GL_RENDERER
  std::string version;    // GL_VERSION
  std::string glslVersion;
  int major = 0;
  int minor = 0;
  bool coreProfile = false;
  bool debugContext = false;
  bool softwareRenderer = false;  // llvmpipe, softpipe, SwiftShader: GPU timer queries lie there
  int maxTextureSize = 0;
};

class Context {
 public:
  virtual ~Context() = default;
  const ContextInfo& info() const { return info_; }
  // Size of the default framebuffer (0x0 when there is none, as headless).
  virtual glm::ivec2 drawableSize() const = 0;
  virtual void makeCurrent() = 0;

 protected:
  ContextInfo info_;
};

// Reads GL strings of the current context and checks for 4.5 core; the error
// names what was found and what to install.
core::Result<ContextInfo> queryCurrentContext(const std::string& platform,
                                              const std::string& eglVendor);
bool isSoftwareRenderer(const std::string& renderer);
std::string describe(const ContextInfo& info);

}  // namespace fovea::gpu
