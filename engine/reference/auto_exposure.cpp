#include "engine/reference/auto_exposure.hpp"

#include <algorithm>
#include <cmath>

namespace fovea::reference {

core::Result<double> autoExposure(std::span<const glm::vec3> lit, glm::ivec2 size,
                                  const AutoExposureReference& settings) {
  const auto pixels =
      static_cast<std::size_t>(std::max(size.x, 0)) * static_cast<std::size_t>(std::max(size.y, 0));
  if (pixels == 0 || lit.size() != pixels)
    return core::fail("automatic exposure: the image holds ", lit.size(), " pixels, expected ",
                      size.x, " x ", size.y, " (at least one)");
  const int grid = settings.grid;
  double sumOfLogs = 0.0;
  for (int j = 0; j < grid; ++j) {
    for (int i = 0; i < grid; ++i) {
      const int x = (2 * i + 1) * size.x / (2 * grid);
      const int yFromBottom = (2 * j + 1) * size.y / (2 * grid);
      const glm::vec3& rgb =
          lit[static_cast<std::size_t>(size.y - 1 - yFromBottom) * std::size_t(size.x) +
              std::size_t(x)];
      double luminance = 0.0;
      const double weights[3] = {0.2126, 0.7152, 0.0722};
      for (int c = 0; c < 3; ++c)
        if (!std::isnan(rgb[c])) luminance += weights[c] * std::max(double(rgb[c]), 0.0);
      sumOfLogs += std::log(settings.delta + luminance);
    }
  }
  const double exposure = settings.key / std::exp(sumOfLogs / double(grid * grid));
  return std::clamp(exposure, settings.minExposure, settings.maxExposure);
}

}  // namespace fovea::reference
