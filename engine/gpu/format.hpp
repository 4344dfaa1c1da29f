#pragma once
// Texture formats the engine uses, with their GL enums for storage, upload
// and read-back.
#include <cstddef>

#include "engine/gpu/gl.hpp"

namespace fovea::gpu {

enum class TextureFormat {
  r8,
  rg8,
  rgba8,
  rgba8_srgb,
  r16f,
  rg16f,
  rgba16f,
  r32f,
  rg32f,
  rgba32f,
  r32ui,
  rgb10a2,
  depth32f,
};

struct FormatInfo {
  GLenum internalFormat;
  GLenum pixelFormat;  // for glTextureSubImage / glGetTextureImage
  GLenum pixelType;
  int channels;
  std::size_t bytesPerPixel;  // of the client-side pixel layout above
  const char* name;
  bool isDepth;
};

const FormatInfo& formatInfo(TextureFormat format);

}  // namespace fovea::gpu
