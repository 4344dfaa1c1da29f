#include "engine/gpu/format.hpp"

#include <cassert>

namespace fovea::gpu {

const FormatInfo& formatInfo(TextureFormat format) {
  // Client layouts are the natural ones for read-back: 8-bit formats as bytes,
  // float formats as 32-bit floats (the driver converts half floats).
  static const FormatInfo table[] = {
      {GL_R8, GL_RED, GL_UNSIGNED_BYTE, 1, 1, "r8", false},
      {GL_RG8, GL_RG, GL_UNSIGNED_BYTE, 2, 2, "rg8", false},
      {GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, "rgba8", false},
      {GL_SRGB8_ALPHA8, GL_RGBA, GL_UNSIGNED_BYTE, 4, 4, "rgba8_srgb", false},
      {GL_R16F, GL_RED, GL_FLOAT, 1, 4, "r16f", false},
      {GL_RG16F, GL_RG, GL_FLOAT, 2, 8, "rg16f", false},
      {GL_RGBA16F, GL_RGBA, GL_FLOAT, 4, 16, "rgba16f", false},
      {GL_R32F, GL_RED, GL_FLOAT, 1, 4, "r32f", false},
      {GL_RG32F, GL_RG, GL_FLOAT, 2, 8, "rg32f", false},
      {GL_RGBA32F, GL_RGBA, GL_FLOAT, 4, 16, "rgba32f", false},
      {GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, 1, 4, "r32ui", false},
      {GL_RGB10_A2, GL_RGBA, GL_FLOAT, 4, 16, "rgb10a2", false},
      {GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT, 1, 4, "depth32f", true},
  };
  const auto index = static_cast<std::size_t>(format);
  assert(index < sizeof(table) / sizeof(table[0]));
  return table[index];
}

}  // namespace fovea::gpu
