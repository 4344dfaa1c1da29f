#include "tools/bench/bench_images.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/image/image_file.hpp"

namespace fovea::tools::bench {

core::Result<void> writeGray(const std::filesystem::path& file, std::span<const float> values,
                             glm::ivec2 size) {
  image::Image8 picture{size.x, size.y, 1, {}};
  picture.pixels.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    picture.pixels[i] =
        static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(values[i], 0.0f, 1.0f)));
  return image::writeImage(file, picture);
}

core::Result<void> writeJndMap(const std::filesystem::path& file, std::span<const float> jnd,
                               glm::ivec2 size, float whiteJnd) {
  std::vector<float> scaled(jnd.size());
  std::transform(jnd.begin(), jnd.end(), scaled.begin(), [&](float j) { return j / whiteJnd; });
  return writeGray(file, scaled, size);
}

}  // namespace fovea::tools::bench
