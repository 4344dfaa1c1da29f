#include "engine/gpu/headless_context.hpp"

#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <epoxy/egl.h>

#include "engine/gpu/gl.hpp"

#include "engine/core/log.hpp"

namespace fovea::gpu {
namespace {

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += length)
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  return false;
}

const char* orText(const char* text, const char* fallback) { return text ? text : fallback; }

struct DisplayChoice {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
};

DisplayChoice openSurfaceless(const char* clientExtensions, std::string& tried) {
  if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    tried += " surfaceless(not offered)";
    return {};
  }
  EGLDisplay display =
      eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr))
    return {display, "EGL surfaceless (Mesa)"};
  tried += " surfaceless(failed)";
  return {};
}

struct Device {
  EGLDeviceEXT handle = nullptr;
  int index = 0;
  bool software = false;  // Mesa's llvmpipe device
  std::string name;       // "EGL device 1 of 2 (/dev/dri/renderD128; EGL_NV_device_cuda)"
};

// eglQueryDevicesEXT's devices, each with what it says of itself.
std::vector<Device> listDevices(const char* clientExtensions) {
  std::vector<Device> devices;
  if (!hasExtension(clientExtensions, "EGL_EXT_platform_device") ||
      !hasExtension(clientExtensions, "EGL_EXT_device_enumeration"))
    return devices;
  EGLDeviceEXT handles[16];
  EGLint count = 0;
  if (!eglQueryDevicesEXT(16, handles, &count)) return devices;
  const bool canQuery = hasExtension(clientExtensions, "EGL_EXT_device_query");
  for (EGLint i = 0; i < count; ++i) {
    Device device{handles[i], static_cast<int>(i), false, ""};
    std::string details;
    if (canQuery) {
      const char* extensions = eglQueryDeviceStringEXT(handles[i], EGL_EXTENSIONS);
      device.software = hasExtension(extensions, "EGL_MESA_device_software");
      if (hasExtension(extensions, "EGL_EXT_device_drm"))
        if (const char* file = eglQueryDeviceStringEXT(handles[i], EGL_DRM_DEVICE_FILE_EXT))
          details = file;
      for (const char* which : {"EGL_NV_device_cuda", "EGL_MESA_device_software"})
        if (hasExtension(extensions, which))
          details += (details.empty() ? "" : "; ") + std::string(which);
    }
    device.name =
        core::concat("EGL device ", i, " of ", count, details.empty() ? "" : " (" + details + ")");
    devices.push_back(std::move(device));
  }
  return devices;
}

DisplayChoice openDevice(const Device& device, std::string& tried) {
  EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device.handle, nullptr);
  if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr))
    return {display, device.name};
  tried += core::concat(" device", device.index, "(failed)");
  return {};
}

// FOVEA_EGL_DEVICE=N: device N only. FOVEA_EGL_PLATFORM=device: the EGL
// devices only, hardware first; =surfaceless: Mesa's surfaceless platform
// only. Otherwise a hardware EGL device (an NVIDIA GPU through glvnd, a Mesa
// DRM device) first, then surfaceless Mesa (what CI has: llvmpipe), then a
// software device.
DisplayChoice openDisplay(std::string& tried) {
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::vector<Device> devices = listDevices(clientExtensions);
  if (const char* wanted = std::getenv("FOVEA_EGL_DEVICE"); wanted && *wanted) {
    for (const Device& device : devices)
      if (std::to_string(device.index) == wanted) return openDevice(device, tried);
    tried += core::concat(" FOVEA_EGL_DEVICE=", wanted, "(no such device: ", devices.size(),
                          " EGL devices)");
    return {};
  }
  const char* platformText = std::getenv("FOVEA_EGL_PLATFORM");
  const std::string platform = platformText ? platformText : "";
  if (!platform.empty() && platform != "device" && platform != "surfaceless") {
    tried += " FOVEA_EGL_PLATFORM=" + platform + "(expected device or surfaceless)";
    return {};
  }
  if (platform != "surfaceless")
    for (const Device& device : devices)
      if (!device.software)
        if (auto chosen = openDevice(device, tried); chosen.display != EGL_NO_DISPLAY)
          return chosen;
  if (platform != "device")
    if (auto chosen = openSurfaceless(clientExtensions, tried); chosen.display != EGL_NO_DISPLAY)
      return chosen;
  if (platform != "surfaceless")
    for (const Device& device : devices)
      if (device.software)
        if (auto chosen = openDevice(device, tried); chosen.display != EGL_NO_DISPLAY)
          return chosen;
  if (devices.empty() && platform != "surfaceless") tried += " device(none listed)";
  return {};
}

// What the driver gives without a version request, to name it in the error.
std::string describeDefaultContext(EGLDisplay display, EGLConfig config) {
  EGLContext fallback = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (fallback == EGL_NO_CONTEXT) return "no OpenGL context of any version could be created";
  std::string found = "no context at all could be made current";
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, fallback)) {
    auto text = [](GLenum name) {
      const auto* value = reinterpret_cast<const char*>(glGetString(name));
      return std::string(value ? value : "(none)");
    };
    found = "the driver offers GL " + text(GL_VERSION) + " on '" + text(GL_RENDERER) + "'";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display, fallback);
  return found;
}

class HeadlessContext final : public Context {
 public:
  HeadlessContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  ~HeadlessContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  glm::ivec2 drawableSize() const override { return {0, 0}; }
  void makeCurrent() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_);
  }
  void setInfo(ContextInfo info) { info_ = std::move(info); }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

}  // namespace

core::Result<std::unique_ptr<Context>> createHeadlessContext(const HeadlessOptions& options) {
  std::string tried;
  auto [display, platform] = openDisplay(tried);
  if (display == EGL_NO_DISPLAY)
    return core::fail("headless EGL: no usable platform (tried:", tried.empty() ? " none" : tried,
                      "); client extensions: '",
                      orText(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), "(none)"),
                      "'. Install Mesa: apt-get install libegl-mesa0 libgl1-mesa-dri");
  const std::string eglVendor = orText(eglQueryString(display, EGL_VENDOR), "(unknown)");
  const char* displayExtensions = eglQueryString(display, EGL_EXTENSIONS);
  auto giveUp = [&](const std::string& why) {
    eglTerminate(display);
    return core::fail("headless EGL (", platform, ", vendor '", eglVendor, "'): ", why,
                      ". Install Mesa: apt-get install libegl-mesa0 libgl1-mesa-dri");
  };
  if (!hasExtension(displayExtensions, "EGL_KHR_surfaceless_context"))
    return giveUp("EGL_KHR_surfaceless_context is missing");
  if (!eglBindAPI(EGL_OPENGL_API)) return giveUp("desktop OpenGL is not offered (eglBindAPI)");

  // No surface is ever made, so any surface type will do (the device
  // platform has no window configs, eglChooseConfig's default).
  const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                     EGL_DONT_CARE, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  const bool noConfig = hasExtension(displayExtensions, "EGL_KHR_no_config_context");
  if (!noConfig &&
      (!eglChooseConfig(display, configAttributes, &config, 1, &configCount) || configCount == 0))
    return giveUp("no EGL config renders desktop OpenGL");

  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                      4,
                                      EGL_CONTEXT_MINOR_VERSION,
                                      5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_CONTEXT_OPENGL_DEBUG,
                                      options.debugContext ? EGL_TRUE : EGL_FALSE,
                                      EGL_NONE};
  EGLContext context = eglCreateContext(display, noConfig ? EGL_NO_CONFIG_KHR : config,
                                        EGL_NO_CONTEXT, contextAttributes);
  if (context == EGL_NO_CONTEXT) {
    const EGLint error = eglGetError();
    return giveUp(core::concat(
        "cannot create an OpenGL 4.5 core context (EGL error 0x", std::hex, error, std::dec, "); ",
        describeDefaultContext(display, noConfig ? EGL_NO_CONFIG_KHR : config)));
  }
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    eglDestroyContext(display, context);
    return giveUp("eglMakeCurrent without a surface failed");
  }
  auto headless = std::make_unique<HeadlessContext>(display, context);
  auto info = queryCurrentContext(platform, eglVendor);
  if (!info) return std::unexpected(info.error());  // the context's destructor cleans up
  core::logDebug("headless context: ", describe(*info));
  headless->setInfo(std::move(*info));
  return std::unique_ptr<Context>(std::move(headless));
}

}  // namespace fovea::gpu
