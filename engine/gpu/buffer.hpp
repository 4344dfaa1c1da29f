#pragma once
// Immutable-storage buffers (glNamedBufferStorage), labelled, and buffer
// textures over them (a shader's samplerBuffer).
#include <cstddef>
#include <span>
#include <string>

#include "engine/gpu/handle.hpp"

namespace fovea::gpu {

class Buffer {
 public:
  // dynamic: may be rewritten with update() (GL_DYNAMIC_STORAGE_BIT).
  Buffer(const std::string& label, std::span<const std::byte> data, bool dynamic = false);
  Buffer(const std::string& label, std::size_t sizeBytes, bool dynamic = true);

  template <class T>
  static Buffer fromSpan(const std::string& label, std::span<const T> values,
                         bool dynamic = false) {
    return Buffer(label, std::as_bytes(values), dynamic);
  }

  GLuint id() const { return handle_.get(); }
  std::size_t sizeBytes() const { return size_; }
  void update(std::size_t offsetBytes, std::span<const std::byte> data);

 private:
  void allocate(const std::string& label, const void* data, bool dynamic);
  static void destroy(GLuint name) { glDeleteBuffers(1, &name); }
  using Handle = GlHandle<GlObjectKind::buffer, destroy>;
  Handle handle_;
  std::size_t size_ = 0;
};

// A GL_TEXTURE_BUFFER over a whole buffer, read in shaders through a
// samplerBuffer / usamplerBuffer. The buffer must outlive it. `format` is an
// internal format such as GL_R32UI; the buffer's texels must not exceed
// maxBufferTextureTexels().
class BufferTexture {
 public:
  BufferTexture(const std::string& label, const Buffer& buffer, GLenum format);
  GLuint id() const { return handle_.get(); }

 private:
  static void destroy(GLuint name) { glDeleteTextures(1, &name); }
  using Handle = GlHandle<GlObjectKind::texture, destroy>;
  Handle handle_;
};
// GL_MAX_TEXTURE_BUFFER_SIZE of the current context (at least 65536 by the spec).
std::size_t maxBufferTextureTexels();

}  // namespace fovea::gpu
