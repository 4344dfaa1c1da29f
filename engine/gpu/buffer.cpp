#include "engine/gpu/buffer.hpp"

#include <algorithm>
#include <cassert>

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {

Buffer::Buffer(const std::string& label, std::span<const std::byte> data, bool dynamic)
    : size_(data.size()) {
  allocate(label, data.empty() ? nullptr : data.data(), dynamic);
}

Buffer::Buffer(const std::string& label, std::size_t sizeBytes, bool dynamic) : size_(sizeBytes) {
  allocate(label, nullptr, dynamic);
}

void Buffer::allocate(const std::string& label, const void* data, bool dynamic) {
  GLuint name = 0;
  glCreateBuffers(1, &name);
  handle_ = Handle(name);
  // A zero-sized store is not allowed; one byte keeps an empty buffer valid.
  glNamedBufferStorage(name, static_cast<GLsizeiptr>(std::max<std::size_t>(size_, 1)), data,
                       dynamic ? GL_DYNAMIC_STORAGE_BIT : 0);
  labelObject(GL_BUFFER, name, label);
}

void Buffer::update(std::size_t offsetBytes, std::span<const std::byte> data) {
  assert(offsetBytes + data.size() <= size_);
  glNamedBufferSubData(id(), static_cast<GLintptr>(offsetBytes),
                       static_cast<GLsizeiptr>(data.size()), data.data());
}

BufferTexture::BufferTexture(const std::string& label, const Buffer& buffer, GLenum format) {
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_BUFFER, 1, &name);
  handle_ = Handle(name);
  glTextureBuffer(name, format, buffer.id());
  labelObject(GL_TEXTURE, name, label);
}

std::size_t maxBufferTextureTexels() {
  GLint texels = 0;
  glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
  return static_cast<std::size_t>(std::max(texels, 0));
}

}  // namespace fovea::gpu
