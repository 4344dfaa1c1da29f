#pragma once
// The temporal error a viewer sees (issue 13, item 5; the paper's Sect. 3.3
// flicker from gaze jitter): per variant, the JND map of the displayed frame
// t against the same variant's frame t − 1, seen from the gaze of frame t.
// The metric is reference/jnd.hpp's; this file only feeds it frame pairs.
//
// The game's runtime path never includes engine/reference (the oracle checks
// the runtime, not the other way round); this file belongs to the headless
// tour's measurement, as tools/bench does, and the window never reaches it.
//
// All variants of a frame are seen by one viewer: at the frame's gaze,
// adapted to the mean luminance of variant 0's previous frame (the full-32
// reference; the bench adapts to its reference frame the same way), so that
// the variants differ only in the images.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>

#include "engine/core/result.hpp"
#include "engine/foveation/display_geometry.hpp"
#include "engine/reference/displayed_luminance.hpp"
#include "engine/reference/jnd.hpp"

namespace fovea::game {

// What the panel emits (cd/m²) for a displayed RGBA8 frame, top row first.
std::vector<float> displayedLuminanceOf(std::span<const std::uint8_t> rgba,
                                        const reference::DisplayModel& model);

struct FrameFlicker {
  std::vector<float> map;  // JND per pixel, top row first
  reference::JndStats stats;
};

class FlickerMeter {
 public:
  FlickerMeter(const foveation::DisplayGeometry& display, std::size_t variants,
               reference::JndSettings settings = {});
  // Frame t's luminance per variant (display size, top row first). Nothing
  // for the first frame; after that one FrameFlicker per variant. Fails on a
  // non-finite JND (the metric's inputs are finite, so that is a bug).
  core::Result<std::vector<FrameFlicker>> measure(std::vector<std::vector<float>> luminance,
                                                  glm::dvec2 gazePx);

 private:
  foveation::DisplayGeometry display_;
  reference::JndSettings settings_;
  std::vector<std::vector<float>> previous_;  // per variant; empty before the first frame
};

}  // namespace fovea::game
