#include "engine/gpu/context.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstring>

#include "engine/gpu/gl.hpp"

namespace fovea::gpu {
namespace {

// Under AddressSanitizer only. Mesa's drivers keep some allocations in their
// own globals, and libEGL / libGLX dlclose the driver at exit, after which
// LeakSanitizer finds those allocations unreachable (112 bytes per process
// with llvmpipe) and fails every test that made a context. Marking each
// loaded DRI driver RTLD_NODELETE keeps it mapped, and them reachable.
void keepGlDriversLoaded() {
#if defined(__SANITIZE_ADDRESS__)
  dl_iterate_phdr(
      [](dl_phdr_info* object, std::size_t, void*) {
        if (object->dlpi_name && std::strstr(object->dlpi_name, "_dri.so"))
          dlopen(object->dlpi_name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
        return 0;
      },
      nullptr);
#endif
}

std::string glString(GLenum name) {
  const auto* text = reinterpret_cast<const char*>(glGetString(name));
  return text ? text : "(none)";
}

}  // namespace

bool isSoftwareRenderer(const std::string& renderer) {
  for (const char* marker :
       {"llvmpipe", "softpipe", "SwiftShader", "Software Rasterizer", "swrast"})
    if (renderer.find(marker) != std::string::npos) return true;
  return false;
}

core::Result<ContextInfo> queryCurrentContext(const std::string& platform,
                                              const std::string& eglVendor) {
  keepGlDriversLoaded();
  ContextInfo info;
  info.platform = platform;
  info.eglVendor = eglVendor;
  info.vendor = glString(GL_VENDOR);
  info.renderer = glString(GL_RENDERER);
  info.version = glString(GL_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &info.major);
  glGetIntegerv(GL_MINOR_VERSION, &info.minor);
  const bool atLeast45 = info.major > 4 || (info.major == 4 && info.minor >= 5);
  GLint profile = 0;
  if (info.major >= 3) glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  info.coreProfile = (profile & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  if (!atLeast45 || !info.coreProfile)
    return core::fail("OpenGL 4.5 core is required but ", platform, " gave GL ", info.version,
                      (info.coreProfile ? " core" : " (not core)"), ", renderer '", info.renderer,
                      "', vendor '", info.vendor, "'",
                      eglVendor.empty() ? "" : ", EGL vendor '" + eglVendor + "'",
                      ". Install Mesa: apt-get install libgl1-mesa-dri libegl-mesa0");
  info.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
  info.debugContext = (flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
  info.softwareRenderer = isSoftwareRenderer(info.renderer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &info.maxTextureSize);
  return info;
}

std::string describe(const ContextInfo& info) {
  return core::concat("GL ", info.version, " on '", info.renderer, "' (", info.vendor, ") via ",
                      info.platform, info.softwareRenderer ? ", software rasteriser" : "");
}

}  // namespace fovea::gpu
