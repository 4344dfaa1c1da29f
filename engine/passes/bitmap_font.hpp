#pragma once
// A 5 x 7 dot bitmap font for labels drawn into debug views by the GPU
// (text_label.hpp), so that what a view says is in the picture itself: in
// screenshots, in the headless tour's frames and in the window without the
// HUD. Upper case, digits and the punctuation labels use; lower case is
// drawn as upper case and any other character as '?'.
#include <cstdint>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::passes {

inline constexpr int kGlyphColumns = 5;
inline constexpr int kGlyphRows = 7;

// One glyph's dots packed in two words: row r (0 = top) in bits
// 5·r .. 5·r + 4 of x for r < 4, of y (from bit 0) for r >= 4; in each row
// bit 4 is the leftmost column.
glm::uvec2 glyphBits(char c);

// Whether the glyph's dot at (column, row) is set, from glyphBits.
bool glyphDot(glm::uvec2 bits, int column, int row);

// Whether the font has its own glyph for `c` (any case).
bool hasGlyph(char c);

}  // namespace fovea::passes
