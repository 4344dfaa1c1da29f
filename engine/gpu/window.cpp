#include "engine/gpu/window.hpp"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <string>

#include "engine/core/log.hpp"
#include "engine/gpu/gl.hpp"

namespace fovea::gpu {
namespace {

std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
  lastGlfwError = core::concat(description, " (GLFW error 0x", std::hex, code, ")");
}

int openWindows = 0;

}  // namespace

core::Result<std::unique_ptr<Window>> Window::create(const WindowOptions& options) {
  glfwSetErrorCallback(onGlfwError);
  if (openWindows == 0 && !glfwInit())
    return core::fail("window: GLFW cannot start: ", lastGlfwError,
                      ". Is there a display? (headless runs use the EGL context; windowed tests "
                      "run under xvfb-run)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debugContext ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SRGB_CAPABLE, GLFW_TRUE);
  GLFWwindow* handle =
      glfwCreateWindow(options.size.x, options.size.y, options.title.c_str(), nullptr, nullptr);
  if (!handle) {
    if (openWindows == 0) glfwTerminate();
    return core::fail("window: cannot create an OpenGL 4.5 core context: ", lastGlfwError,
                      ". Install Mesa: apt-get install libgl1-mesa-dri libegl-mesa0");
  }
  ++openWindows;
  std::unique_ptr<Window> window(new Window(handle));
  glfwMakeContextCurrent(handle);
  glfwSwapInterval(options.vsync ? 1 : 0);
  auto info = queryCurrentContext(core::concat("GLFW ", glfwGetVersionString()), "");
  if (!info) return std::unexpected(info.error());
  window->info_ = std::move(*info);
  return window;
}

Window::~Window() {
  glfwDestroyWindow(window_);
  if (--openWindows == 0) glfwTerminate();
}

glm::ivec2 Window::drawableSize() const {
  glm::ivec2 size{0};
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

void Window::makeCurrent() { glfwMakeContextCurrent(window_); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::pollEvents() { glfwPollEvents(); }
bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::setVsync(bool on) { glfwSwapInterval(on ? 1 : 0); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::toggleFullscreen() {
  if (!fullscreen_) {
    GLFWmonitor* monitor = glfwGetPrimaryMonitor();
    if (!monitor) return;  // no monitor (e.g. some virtual displays): stay windowed
    glfwGetWindowPos(window_, &windowedPos_.x, &windowedPos_.y);
    glfwGetWindowSize(window_, &windowedSize_.x, &windowedSize_.y);
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
  } else {
    glfwSetWindowMonitor(window_, nullptr, windowedPos_.x, windowedPos_.y, windowedSize_.x,
                         windowedSize_.y, GLFW_DONT_CARE);
  }
  fullscreen_ = !fullscreen_;
}

std::optional<glm::dvec2> Window::cursorPosition() const {
  glm::dvec2 position;
  glfwGetCursorPos(window_, &position.x, &position.y);
  int width = 0, height = 0;
  glfwGetWindowSize(window_, &width, &height);
  if (position.x < 0 || position.y < 0 || position.x >= width || position.y >= height)
    return std::nullopt;
  // Window coordinates to framebuffer pixels (they differ on HiDPI screens).
  const glm::dvec2 scale = glm::dvec2(drawableSize()) / glm::dvec2(width, height);
  return position * scale;
}

bool Window::keyDown(int glfwKey) const { return glfwGetKey(window_, glfwKey) == GLFW_PRESS; }
bool Window::mouseButtonDown(int glfwButton) const {
  return glfwGetMouseButton(window_, glfwButton) == GLFW_PRESS;
}

}  // namespace fovea::gpu
