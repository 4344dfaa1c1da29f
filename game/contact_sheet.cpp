#include "game/contact_sheet.hpp"

#include <cstring>

namespace fovea::game {

int contactSheetShrink(int width, int maxWidth) {
  if (width <= maxWidth || maxWidth <= 0) return 1;
  return (width + maxWidth - 1) / maxWidth;
}

image::Image8 shrinkByBoxAverage(const image::Image8& image, int factor) {
  if (factor <= 1) return image;
  const int width = image.width / factor, height = image.height / factor, channels = image.channels;
  image::Image8 out{width, height, channels,
                    std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * channels)};
  const unsigned area = static_cast<unsigned>(factor * factor);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c) {
        unsigned sum = 0;
        for (int dy = 0; dy < factor; ++dy)
          for (int dx = 0; dx < factor; ++dx)
            sum += image.pixels[(static_cast<std::size_t>(y * factor + dy) * image.width +
                                 static_cast<std::size_t>(x * factor + dx)) *
                                    channels +
                                c];
        out.pixels[(static_cast<std::size_t>(y) * width + x) * channels + c] =
            static_cast<std::uint8_t>((sum + area / 2) / area);
      }
  return out;
}

core::Result<image::Image8> composeContactSheet(const std::vector<std::vector<image::Image8>>& rows,
                                                int gapPx) {
  if (rows.empty() || rows.front().empty())
    return core::fail("contact sheet: no tiles (expected at least one row of at least one tile)");
  const image::Image8& first = rows.front().front();
  const std::size_t columns = rows.front().size();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != columns)
      return core::fail("contact sheet: row ", r, " has ", rows[r].size(), " tiles, expected ",
                        columns, " like row 0");
    for (std::size_t c = 0; c < columns; ++c) {
      const image::Image8& tile = rows[r][c];
      if (tile.width != first.width || tile.height != first.height ||
          tile.channels != first.channels)
        return core::fail("contact sheet: tile (row ", r, ", column ", c, ") is ", tile.width, "x",
                          tile.height, " with ", tile.channels, " channels, expected ", first.width,
                          "x", first.height, " with ", first.channels,
                          " channels like the first tile");
      if (tile.pixels.size() != static_cast<std::size_t>(tile.width) * tile.height * tile.channels)
        return core::fail("contact sheet: tile (row ", r, ", column ", c, ") holds ",
                          tile.pixels.size(), " bytes, expected ", tile.width, "x", tile.height,
                          "x", tile.channels);
    }
  }
  const int channels = first.channels;
  const int width = static_cast<int>(columns) * (first.width + gapPx) + gapPx;
  const int height = static_cast<int>(rows.size()) * (first.height + gapPx) + gapPx;
  image::Image8 sheet{width, height, channels,
                      std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height * channels,
                                                kContactSheetGapGrey)};
  if (channels == 4)  // an opaque gap
    for (std::size_t i = 3; i < sheet.pixels.size(); i += 4) sheet.pixels[i] = 255;
  const std::size_t tileRowBytes = static_cast<std::size_t>(first.width) * channels;
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < columns; ++c) {
      const int left = gapPx + static_cast<int>(c) * (first.width + gapPx);
      const int top = gapPx + static_cast<int>(r) * (first.height + gapPx);
      for (int y = 0; y < first.height; ++y)
        std::memcpy(&sheet.pixels[(static_cast<std::size_t>(top + y) * width + left) * channels],
                    &rows[r][c].pixels[static_cast<std::size_t>(y) * tileRowBytes], tileRowBytes);
    }
  return sheet;
}

}  // namespace fovea::game
