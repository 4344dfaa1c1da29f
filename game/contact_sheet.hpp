#pragma once
// The headless tour's contact sheet, the one picture to open first: one row
// per sampled tour frame, one column per view (full AO | gaze-dependent AO
// with the gaze marked | the ROI mask with the gaze marked). Tiles are shrunk
// by a whole factor (a box average) so the sheet fits on a screen, and set
// apart by a grey gap.
#include <cstdint>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/image/image_file.hpp"

namespace fovea::game {

// The smallest whole factor that brings `width` to at most `maxWidth` pixels.
int contactSheetShrink(int width, int maxWidth);

// Each output pixel is the rounded mean of a factor × factor block; edge
// pixels that do not fill a block are dropped. Factor 1 returns a copy.
image::Image8 shrinkByBoxAverage(const image::Image8& image, int factor);

inline constexpr std::uint8_t kContactSheetGapGrey = 64;

// Lays `rows` out as a grid with `gapPx` of grey between tiles and around
// them. Every row holds the same number of tiles, and every tile has the
// same size and channel count; otherwise the error names the tile.
core::Result<image::Image8> composeContactSheet(const std::vector<std::vector<image::Image8>>& rows,
                                                int gapPx);

}  // namespace fovea::game
