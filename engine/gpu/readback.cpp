#include "engine/gpu/readback.hpp"

#include <algorithm>
#include <cassert>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/gl.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::gpu {
namespace {

std::vector<std::uint8_t> toUint8(std::span<const std::byte> bytes) {
  std::vector<std::uint8_t> out(bytes.size());
  std::transform(bytes.begin(), bytes.end(), out.begin(),
                 [](std::byte b) { return std::to_integer<std::uint8_t>(b); });
  return out;
}

}  // namespace

void dumpReadback(std::string_view label, glm::ivec2 size, std::span<const std::byte> bytes) {
  const char* dir = std::getenv("FOVEA_READBACK_DUMP_DIR");
  if (!dir || !*dir) return;
  static int count = 0;
  std::string name(label);
  // Labels hold spaces and slashes ("ssao rate 2"); a file name should not.
  std::replace_if(
      name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); },
      '_');
  char prefix[16];
  std::snprintf(prefix, sizeof prefix, "%05d-", count++);
  const auto path = std::filesystem::path(dir) / (prefix + name + "-" + std::to_string(size.x) +
                                                  "x" + std::to_string(size.y) + ".raw");
  std::ofstream(path, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
}

void flipRows(std::span<std::byte> pixels, std::size_t rowBytes) {
  assert(rowBytes > 0 && pixels.size() % rowBytes == 0);
  const std::size_t rows = pixels.size() / rowBytes;
  for (std::size_t y = 0; y < rows / 2; ++y)
    std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(y * rowBytes),
                     pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * rowBytes),
                     pixels.begin() + static_cast<std::ptrdiff_t>((rows - 1 - y) * rowBytes));
}

std::vector<std::uint8_t> readRgba8(const Texture2D& texture, RowOrder rows) {
  assert(formatInfo(texture.format()).bytesPerPixel == 4 &&
         formatInfo(texture.format()).pixelType == GL_UNSIGNED_BYTE);
  return toUint8(texture.readBytes(rows));
}

std::vector<std::uint8_t> readRgba8(const Framebuffer& framebuffer, RowOrder rows) {
  const glm::ivec2 size{framebuffer.width(), framebuffer.height()};
  const auto rowBytes = static_cast<std::size_t>(size.x) * 4;
  std::vector<std::byte> pixels(rowBytes * static_cast<std::size_t>(size.y));
  if (framebuffer.id() == 0) glNamedFramebufferReadBuffer(0, GL_BACK);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.id());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadnPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE,
                static_cast<GLsizei>(pixels.size()), pixels.data());
  dumpReadback(framebuffer.id() == 0 ? "default framebuffer" : "framebuffer", size, pixels);
  if (rows == RowOrder::topFirst && !pixels.empty()) flipRows(pixels, rowBytes);
  return toUint8(pixels);
}

}  // namespace fovea::gpu
