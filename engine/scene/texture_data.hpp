#pragma once
// A decoded texture on the CPU: 8-bit RGBA, rows top to bottom (as images are
// stored in files; the GPU upload flips nothing because glTF UVs have their
// origin at the top-left as well).
#include <cstdint>
#include <string>
#include <vector>

namespace fovea::scene {

struct TextureData {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba8;  // width * height * 4 bytes
  bool srgb = true;                 // base-colour textures are sRGB-encoded
};

}  // namespace fovea::scene
