#pragma once
// Image files through OpenImageIO (PNG, EXR, ... by extension). Writes are
// atomic: a temporary file beside the target is renamed over it, so a
// screenshot or report image is there whole or not at all.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "engine/core/result.hpp"

namespace fovea::image {

// Pixels in rows, top row first, `channels` interleaved values per pixel.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<std::uint8_t> pixels;
};

struct ImageFloat {
  int width = 0;
  int height = 0;
  int channels = 0;
  std::vector<float> pixels;
};

core::Result<void> writeImage(const std::filesystem::path& path, const Image8& image);
core::Result<void> writeImage(const std::filesystem::path& path, const ImageFloat& image);
core::Result<Image8> readImage8(const std::filesystem::path& path);
core::Result<ImageFloat> readImageFloat(const std::filesystem::path& path);

}  // namespace fovea::image
