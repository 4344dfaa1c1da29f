#pragma once
// Vertex array objects set up with direct state access.
#include <string>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/handle.hpp"

namespace fovea::gpu {

class VertexArray {
 public:
  explicit VertexArray(const std::string& label);
  GLuint id() const { return handle_.get(); }

  void setVertexBuffer(GLuint binding, const Buffer& buffer, GLintptr offset, GLsizei stride);
  // A float attribute read from `binding` at `offset` bytes into each vertex.
  void setFloatAttribute(GLuint location, GLuint binding, GLint components, GLuint offset);
  void setIndexBuffer(const Buffer& buffer);
  void bind() const { glBindVertexArray(id()); }

 private:
  static void destroy(GLuint name) { glDeleteVertexArrays(1, &name); }
  using Handle = GlHandle<GlObjectKind::vertexArray, destroy>;
  Handle handle_;
};

}  // namespace fovea::gpu
