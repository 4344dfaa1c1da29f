#pragma once
// A GLFW window with an OpenGL 4.5 core context (the game's context). GLFW
// stays inside this file pair; callers see plain types.
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "engine/gpu/context.hpp"
#include "engine/gpu/keys.hpp"

struct GLFWwindow;

namespace fovea::gpu {

struct WindowOptions {
  std::string title = "fovea";
  glm::ivec2 size{1280, 720};
  bool vsync = true;
  bool debugContext = true;
  bool visible = true;
};

class Window final : public Context {
 public:
  static core::Result<std::unique_ptr<Window>> create(const WindowOptions& options);
  ~Window() override;

  glm::ivec2 drawableSize() const override;
  void makeCurrent() override;
  void swapBuffers();
  void pollEvents();
  bool shouldClose() const;
  void requestClose();
  void setVsync(bool on);
  void setTitle(const std::string& title);
  void toggleFullscreen();
  bool isFullscreen() const { return fullscreen_; }
  // Cursor position in window pixels, origin top-left; nullopt when outside.
  std::optional<glm::dvec2> cursorPosition() const;
  bool keyDown(Key key) const;
  bool mouseButtonDown(MouseButton button) const;
  GLFWwindow* handle() const { return window_; }

 private:
  explicit Window(GLFWwindow* window) : window_(window) {}
  GLFWwindow* window_;
  bool fullscreen_ = false;
  glm::ivec2 windowedPos_{0};
  glm::ivec2 windowedSize_{0};
};

}  // namespace fovea::gpu
