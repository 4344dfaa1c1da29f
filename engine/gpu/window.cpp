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

// gpu::Key and gpu::MouseButton to GLFW's codes; the only place they meet.
int glfwKeyCode(Key key) {
  switch (key) {
    case Key::W: return GLFW_KEY_W;
    case Key::A: return GLFW_KEY_A;
    case Key::S: return GLFW_KEY_S;
    case Key::D: return GLFW_KEY_D;
    case Key::Up: return GLFW_KEY_UP;
    case Key::Down: return GLFW_KEY_DOWN;
    case Key::Left: return GLFW_KEY_LEFT;
    case Key::Right: return GLFW_KEY_RIGHT;
    case Key::LeftShift: return GLFW_KEY_LEFT_SHIFT;
    case Key::RightShift: return GLFW_KEY_RIGHT_SHIFT;
    case Key::J: return GLFW_KEY_J;
    case Key::L: return GLFW_KEY_L;
    case Key::I: return GLFW_KEY_I;
    case Key::K: return GLFW_KEY_K;
    case Key::Digit0: return GLFW_KEY_0;
    case Key::Digit1: return GLFW_KEY_1;
    case Key::Digit2: return GLFW_KEY_2;
    case Key::Digit3: return GLFW_KEY_3;
    case Key::Digit4: return GLFW_KEY_4;
    case Key::Digit5: return GLFW_KEY_5;
    case Key::Digit6: return GLFW_KEY_6;
    case Key::Digit7: return GLFW_KEY_7;
    case Key::Digit8: return GLFW_KEY_8;
    case Key::Digit9: return GLFW_KEY_9;
    case Key::M: return GLFW_KEY_M;
    case Key::T: return GLFW_KEY_T;
    case Key::E: return GLFW_KEY_E;
    case Key::B: return GLFW_KEY_B;
    case Key::V: return GLFW_KEY_V;
    case Key::G: return GLFW_KEY_G;
    case Key::H: return GLFW_KEY_H;
    case Key::P: return GLFW_KEY_P;
    case Key::Tab: return GLFW_KEY_TAB;
    case Key::Escape: return GLFW_KEY_ESCAPE;
    case Key::F1: return GLFW_KEY_F1;
    case Key::F9: return GLFW_KEY_F9;
    case Key::F11: return GLFW_KEY_F11;
    case Key::LeftBracket: return GLFW_KEY_LEFT_BRACKET;
    case Key::RightBracket: return GLFW_KEY_RIGHT_BRACKET;
  }
  return GLFW_KEY_UNKNOWN;
}

int glfwButtonCode(MouseButton button) {
  switch (button) {
    case MouseButton::Right: return GLFW_MOUSE_BUTTON_RIGHT;
  }
  return GLFW_MOUSE_BUTTON_RIGHT;
}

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

bool Window::keyDown(Key key) const { return glfwGetKey(window_, glfwKeyCode(key)) == GLFW_PRESS; }
bool Window::mouseButtonDown(MouseButton button) const {
  return glfwGetMouseButton(window_, glfwButtonCode(button)) == GLFW_PRESS;
}

}  // namespace fovea::gpu
