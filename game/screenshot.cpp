#include "game/screenshot.hpp"

#include "engine/gpu/readback.hpp"

namespace fovea::game {

image::Image8 readDisplay(const gpu::Texture2D& display) {
  return {display.width(), display.height(), 4, gpu::readRgba8(display, gpu::RowOrder::topFirst)};
}

core::Result<void> saveDisplay(const gpu::Texture2D& display, const std::filesystem::path& file) {
  return image::writeImage(file, readDisplay(display));
}

core::Result<void> saveFramebuffer(const gpu::Framebuffer& framebuffer,
                                   const std::filesystem::path& file) {
  return image::writeImage(file, {framebuffer.width(), framebuffer.height(), 4,
                                  gpu::readRgba8(framebuffer, gpu::RowOrder::topFirst)});
}

}  // namespace fovea::game
