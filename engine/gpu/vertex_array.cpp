#include "engine/gpu/vertex_array.hpp"

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {

VertexArray::VertexArray(const std::string& label) {
  GLuint name = 0;
  glCreateVertexArrays(1, &name);
  handle_ = Handle(name);
  labelObject(GL_VERTEX_ARRAY, name, label);
}

void VertexArray::setVertexBuffer(GLuint binding, const Buffer& buffer, GLintptr offset,
                                  GLsizei stride) {
  glVertexArrayVertexBuffer(id(), binding, buffer.id(), offset, stride);
}

void VertexArray::setFloatAttribute(GLuint location, GLuint binding, GLint components,
                                    GLuint offset) {
  glEnableVertexArrayAttrib(id(), location);
  glVertexArrayAttribFormat(id(), location, components, GL_FLOAT, GL_FALSE, offset);
  glVertexArrayAttribBinding(id(), location, binding);
}

void VertexArray::setIndexBuffer(const Buffer& buffer) {
  glVertexArrayElementBuffer(id(), buffer.id());
}

}  // namespace fovea::gpu
