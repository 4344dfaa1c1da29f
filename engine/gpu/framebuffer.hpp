#pragma once
// Framebuffer objects over Texture2D attachments, checked for completeness;
// and the window's default framebuffer behind the same type.
#include <cstddef>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/handle.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::gpu {

class Framebuffer {
 public:
  // All attachments must have the same size; colour attachment i goes to
  // GL_COLOR_ATTACHMENTi and fragment output location i.
  static core::Result<Framebuffer> create(const std::string& label,
                                          const std::vector<const Texture2D*>& colors,
                                          const Texture2D* depth);
  // The default framebuffer (name 0) of the current context, of the given size.
  static Framebuffer defaultFramebuffer(int width, int height);

  GLuint id() const { return handle_.get(); }
  int width() const { return width_; }
  int height() const { return height_; }
  // Binds for drawing and sets the viewport to the whole framebuffer.
  void bind() const;
  // Copies colour attachment 0 (for the default framebuffer, the back
  // buffer) onto the whole of `target`, nearest-neighbour when sizes differ.
  void blitColorTo(const Framebuffer& target) const;

 private:
  Framebuffer(GLuint name, int width, int height) : handle_(name), width_(width), height_(height) {}
  static void destroy(GLuint name) { glDeleteFramebuffers(1, &name); }
  GlHandle<GlObjectKind::framebuffer, destroy> handle_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace fovea::gpu
