#pragma once
// Immutable-storage 2D textures (glTextureStorage2D), labelled, with checked
// sizes, upload and read-back.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/gpu/format.hpp"
#include "engine/gpu/handle.hpp"
#include "engine/gpu/readback.hpp"

namespace fovea::gpu {

struct TextureDesc2D {
  int width = 0;
  int height = 0;
  TextureFormat format = TextureFormat::rgba8;
  int mipLevels = 1;
};

// Counts of GL texture allocations, so tests can prove what was (not) allocated.
struct TextureStats {
  std::uint64_t created = 0;
  std::uint64_t alive = 0;
};
const TextureStats& textureStats();

class Texture2D {
 public:
  // Fails (no GL call) on a size of 0, negative, or above GL_MAX_TEXTURE_SIZE.
  static core::Result<Texture2D> create(const std::string& label, const TextureDesc2D& desc);
  // A texture another engine owns (a name it made with plain GL), to import
  // into a render graph: never deleted here. The caller states its size and
  // format.
  static Texture2D borrow(GLuint name, const std::string& label, const TextureDesc2D& desc);

  Texture2D(Texture2D&&) noexcept;
  Texture2D& operator=(Texture2D&&) noexcept;
  ~Texture2D();

  GLuint id() const { return handle_ ? handle_.get() : borrowed_; }
  // Unique to this texture object in the process, never reused: GL may hand
  // a deleted texture's name to a new one, so caches keyed by id() could
  // mistake the new texture for the old.
  std::uint64_t serial() const { return serial_; }
  int width() const { return desc_.width; }
  int height() const { return desc_.height; }
  TextureFormat format() const { return desc_.format; }
  const TextureDesc2D& desc() const { return desc_; }
  const std::string& label() const { return label_; }
  void relabel(const std::string& label);

  // Uploads level 0 from client memory laid out as formatInfo(format()) says.
  void upload(std::span<const std::byte> pixels);
  // Reads level 0 back in the client layout (bytes or 32-bit floats per
  // channel), rows in GL's order unless asked otherwise (readback.hpp).
  std::vector<std::byte> readBytes(RowOrder rows = RowOrder::bottomFirst) const;
  std::vector<float> readFloats(RowOrder rows = RowOrder::bottomFirst) const;  // float, depth

 private:
  Texture2D(GLuint name, const std::string& label, const TextureDesc2D& desc);
  static void destroy(GLuint name);
  GlHandle<GlObjectKind::texture, destroy> handle_;
  TextureDesc2D desc_;
  std::string label_;
  GLuint borrowed_ = 0;  // a name owned elsewhere (borrow())
  std::uint64_t serial_ = 0;
};

GLint maxTextureSize();

}  // namespace fovea::gpu
