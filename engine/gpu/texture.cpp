#include "engine/gpu/texture.hpp"

#include <atomic>
#include <cassert>

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {
namespace {

TextureStats stats;

}  // namespace

const TextureStats& textureStats() { return stats; }

GLint maxTextureSize() {
  GLint size = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &size);
  return size;
}

core::Result<Texture2D> Texture2D::create(const std::string& label, const TextureDesc2D& desc) {
  const GLint limit = maxTextureSize();
  if (desc.width <= 0 || desc.height <= 0)
    return core::fail("texture '", label, "': size ", desc.width, "x", desc.height,
                      " is empty; expected at least 1x1");
  if (desc.width > limit || desc.height > limit)
    return core::fail("texture '", label, "': size ", desc.width, "x", desc.height,
                      " exceeds GL_MAX_TEXTURE_SIZE ", limit);
  if (desc.mipLevels < 1) return core::fail("texture '", label, "': mip levels must be >= 1");
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &name);
  glTextureStorage2D(name, desc.mipLevels, formatInfo(desc.format).internalFormat, desc.width,
                     desc.height);
  // Sampling defaults suit render targets: no filtering across texels, no wrap.
  glTextureParameteri(name, GL_TEXTURE_MIN_FILTER,
                      desc.mipLevels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
  glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(name, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(name, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  labelObject(GL_TEXTURE, name, label);
  ++stats.created;
  ++stats.alive;
  return Texture2D(name, label, desc);
}

Texture2D Texture2D::borrow(GLuint name, const std::string& label, const TextureDesc2D& desc) {
  Texture2D texture(0, label, desc);
  texture.borrowed_ = name;
  return texture;
}

Texture2D::Texture2D(GLuint name, const std::string& label, const TextureDesc2D& desc)
    : handle_(name), desc_(desc), label_(label) {
  static std::atomic<std::uint64_t> nextSerial{1};
  serial_ = nextSerial++;
}

Texture2D::Texture2D(Texture2D&&) noexcept = default;
Texture2D& Texture2D::operator=(Texture2D&&) noexcept = default;
Texture2D::~Texture2D() = default;

void Texture2D::destroy(GLuint name) {
  glDeleteTextures(1, &name);
  --stats.alive;
}

void Texture2D::relabel(const std::string& label) {
  if (label == label_) return;
  label_ = label;
  labelObject(GL_TEXTURE, id(), label);
}

void Texture2D::upload(std::span<const std::byte> pixels) {
  const auto& info = formatInfo(desc_.format);
  assert(pixels.size() == info.bytesPerPixel * static_cast<size_t>(desc_.width * desc_.height));
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(id(), 0, 0, 0, desc_.width, desc_.height, info.pixelFormat, info.pixelType,
                      pixels.data());
}

std::vector<std::byte> Texture2D::readBytes(RowOrder rows) const {
  const auto& info = formatInfo(desc_.format);
  std::vector<std::byte> pixels(info.bytesPerPixel * static_cast<size_t>(desc_.width) *
                                static_cast<size_t>(desc_.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(id(), 0, info.pixelFormat, info.pixelType, static_cast<GLsizei>(pixels.size()),
                    pixels.data());
  dumpReadback(label_, {desc_.width, desc_.height}, pixels);
  if (rows == RowOrder::topFirst)
    flipRows(pixels, pixels.size() / static_cast<size_t>(desc_.height));
  return pixels;
}

std::vector<float> Texture2D::readFloats(RowOrder rows) const {
  const auto& info = formatInfo(desc_.format);
  assert(info.pixelType == GL_FLOAT);
  std::vector<float> values(static_cast<size_t>(info.channels) * static_cast<size_t>(desc_.width) *
                            static_cast<size_t>(desc_.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(id(), 0, info.pixelFormat, GL_FLOAT,
                    static_cast<GLsizei>(values.size() * sizeof(float)), values.data());
  dumpReadback(label_, {desc_.width, desc_.height}, std::as_bytes(std::span(values)));
  if (rows == RowOrder::topFirst)
    flipRows(std::as_writable_bytes(std::span(values)),
             values.size() * sizeof(float) / static_cast<size_t>(desc_.height));
  return values;
}

}  // namespace fovea::gpu
