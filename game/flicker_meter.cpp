#include "game/flicker_meter.hpp"

#include <cassert>
#include <cmath>

namespace fovea::game {

std::vector<float> displayedLuminanceOf(std::span<const std::uint8_t> rgba,
                                        const reference::DisplayModel& model) {
  std::vector<float> out(rgba.size() / 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const glm::u8vec3 code(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
    out[i] = static_cast<float>(reference::displayedLuminance(code, model));
  }
  return out;
}

FlickerMeter::FlickerMeter(const foveation::DisplayGeometry& display, std::size_t variants,
                           reference::JndSettings settings)
    : display_(display), settings_(settings), previous_(variants) {}

core::Result<std::vector<FrameFlicker>> FlickerMeter::measure(
    std::vector<std::vector<float>> luminance, glm::dvec2 gazePx) {
  assert(luminance.size() == previous_.size() && !luminance.empty());
  std::vector<FrameFlicker> out;
  const glm::ivec2 size = display_.renderPx;
  const auto view = [size](const std::vector<float>& values) {
    return image::GrayView{size.x, size.y, values};
  };
  if (!previous_.front().empty()) {
    std::vector<reference::JndReference> references;
    for (const auto& before : previous_) {
      auto reference = reference::JndReference::make(view(before), settings_);
      if (!reference) return core::fail("flicker: frame t − 1: ", reference.error().message);
      references.push_back(std::move(*reference));
    }
    auto viewer =
        reference::JndViewer::make(display_, gazePx, references.front().meanCdM2(), settings_);
    if (!viewer) return core::fail("flicker: ", viewer.error().message);
    for (std::size_t v = 0; v < luminance.size(); ++v) {
      auto contrasts = reference::bandContrasts(view(luminance[v]), references[v]);
      if (!contrasts) return core::fail("flicker: frame t: ", contrasts.error().message);
      auto map = reference::jndMap(*contrasts, *viewer);
      if (!map) return core::fail("flicker: ", map.error().message);
      for (std::size_t i = 0; i < map->size(); ++i)
        if (!std::isfinite((*map)[i]))
          return core::fail("flicker: variant ", v, ": the JND at pixel (", i % size.x, ", ",
                            i / size.x, ") is ", (*map)[i], " (expected a finite value)");
      FrameFlicker frame;
      frame.stats =
          reference::summarizeJnd(*map, viewer->eccentricityDeg(), settings_.pixelBeta).all;
      frame.map = std::move(*map);
      out.push_back(std::move(frame));
    }
  }
  previous_ = std::move(luminance);
  return out;
}

}  // namespace fovea::game
