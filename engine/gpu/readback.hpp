#pragma once
// Reading what the GPU drew back to client memory: a texture's level 0
// (Texture2D::readBytes / readFloats) or a framebuffer's colour buffer (the
// window's back buffer for the default one). GL hands
// rows bottom first; image files, and everything shown to a person, want the
// top row first. Every read-back in the engine, the tools and the game goes
// through these.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::gpu {

class Framebuffer;
class Texture2D;

enum class RowOrder {
  bottomFirst,  // GL's order (glGetTextureImage, glReadPixels); the CPU references use it
  topFirst,     // image files' order
};

// Reverses the order of the rows of `rowBytes` bytes each (between the two
// RowOrders). pixels.size() must be a multiple of rowBytes.
void flipRows(std::span<std::byte> pixels, std::size_t rowBytes);

// An RGBA8 texture (rgba8 or rgba8_srgb: what a display shows) as 4 bytes a
// pixel, ready for image::Image8.
std::vector<std::uint8_t> readRgba8(const Texture2D& texture, RowOrder rows);
// Colour attachment 0 of `framebuffer`, as 4 bytes a pixel; for the default
// framebuffer the back buffer (what the window shows after the next swap).
std::vector<std::uint8_t> readRgba8(const Framebuffer& framebuffer, RowOrder rows);

// With FOVEA_READBACK_DUMP_DIR set, every read-back above (and
// Texture2D::readBytes / readFloats) also writes its bytes, as GL gave them
// (rows bottom first), to NNNNN-LABEL-WxH.raw in that folder, NNNNN counting
// the process's read-backs. A change meant to leave every image the tests
// compare unchanged (issue 29) is checked by running the tests before and
// after it and comparing the two folders byte for byte (docs/shaders.md).
void dumpReadback(std::string_view label, glm::ivec2 size, std::span<const std::byte> bytes);

}  // namespace fovea::gpu
