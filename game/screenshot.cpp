#include "game/screenshot.hpp"

namespace fovea::game {
namespace {

// GL gives the bottom row first; images start at the top.
image::Image8 fromGlRows(int width, int height, const std::vector<std::byte>& rgba8) {
  image::Image8 picture{width, height, 4, {}};
  picture.pixels.assign(reinterpret_cast<const std::uint8_t*>(rgba8.data()),
                        reinterpret_cast<const std::uint8_t*>(rgba8.data()) + rgba8.size());
  image::flipRows(picture.pixels, picture.width, picture.height, 4);
  return picture;
}

}  // namespace

image::Image8 readDisplay(const gpu::Texture2D& display) {
  return fromGlRows(display.width(), display.height(), display.readBytes());
}

core::Result<void> saveDisplay(const gpu::Texture2D& display, const std::filesystem::path& file) {
  return image::writeImage(file, readDisplay(display));
}

core::Result<void> saveFramebuffer(const gpu::Framebuffer& framebuffer,
                                   const std::filesystem::path& file) {
  return image::writeImage(
      file, fromGlRows(framebuffer.width(), framebuffer.height(), framebuffer.readRgba8()));
}

}  // namespace fovea::game
