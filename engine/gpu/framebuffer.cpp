#include "engine/gpu/framebuffer.hpp"

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {

core::Result<Framebuffer> Framebuffer::create(const std::string& label,
                                              const std::vector<const Texture2D*>& colors,
                                              const Texture2D* depth) {
  const Texture2D* first = !colors.empty() ? colors.front() : depth;
  if (!first) return core::fail("framebuffer '", label, "': no attachments");
  for (const Texture2D* texture : colors) {
    if (formatInfo(texture->format()).isDepth)
      return core::fail("framebuffer '", label, "': depth texture '", texture->label(),
                        "' given as a colour attachment");
  }
  if (depth && !formatInfo(depth->format()).isDepth)
    return core::fail("framebuffer '", label, "': '", depth->label(), "' is not a depth format");
  auto all = colors;
  if (depth) all.push_back(depth);
  for (const Texture2D* texture : all) {
    if (texture->width() != first->width() || texture->height() != first->height())
      return core::fail("framebuffer '", label, "': attachment '", texture->label(), "' is ",
                        texture->width(), "x", texture->height(), ", expected ", first->width(),
                        "x", first->height(), " like '", first->label(), "'");
  }

  GLuint name = 0;
  glCreateFramebuffers(1, &name);
  Framebuffer framebuffer(name, first->width(), first->height());
  std::vector<GLenum> drawBuffers;
  for (size_t i = 0; i < colors.size(); ++i) {
    const GLenum attachment = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
    glNamedFramebufferTexture(name, attachment, colors[i]->id(), 0);
    drawBuffers.push_back(attachment);
  }
  if (depth) glNamedFramebufferTexture(name, GL_DEPTH_ATTACHMENT, depth->id(), 0);
  if (drawBuffers.empty()) {
    glNamedFramebufferDrawBuffer(name, GL_NONE);
  } else {
    glNamedFramebufferDrawBuffers(name, static_cast<GLsizei>(drawBuffers.size()),
                                  drawBuffers.data());
  }
  const GLenum status = glCheckNamedFramebufferStatus(name, GL_DRAW_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    return core::fail("framebuffer '", label, "': incomplete (status 0x", std::hex, status, ")");
  labelObject(GL_FRAMEBUFFER, name, label);
  return framebuffer;
}

Framebuffer Framebuffer::defaultFramebuffer(int width, int height) {
  return Framebuffer(0, width, height);
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, id());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::blitColorTo(const Framebuffer& target) const {
  glBlitNamedFramebuffer(id(), target.id(), 0, 0, width_, height_, 0, 0, target.width_,
                         target.height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

}  // namespace fovea::gpu
