#include "game/screenshot.hpp"

namespace fovea::game {

image::Image8 readDisplay(const gpu::Texture2D& display) {
  image::Image8 picture{display.width(), display.height(), 4, {}};
  const auto bytes = display.readBytes();
  picture.pixels.assign(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                        reinterpret_cast<const std::uint8_t*>(bytes.data()) + bytes.size());
  image::flipRows(picture.pixels, picture.width, picture.height, 4);
  return picture;
}

core::Result<void> saveDisplay(const gpu::Texture2D& display, const std::filesystem::path& file) {
  return image::writeImage(file, readDisplay(display));
}

}  // namespace fovea::game
