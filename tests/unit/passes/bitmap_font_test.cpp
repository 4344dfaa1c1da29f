// The label font's glyphs (engine/passes/bitmap_font.hpp), checked dot by
// dot for glyphs whose shape is fixed by their meaning, and as a set: no
// two characters look alike, lower case is upper case, the rest is '?'.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <utility>

#include "engine/passes/bitmap_font.hpp"

namespace {

using fovea::passes::glyphBits;
using fovea::passes::glyphDot;
using fovea::passes::hasGlyph;
using fovea::passes::kGlyphColumns;
using fovea::passes::kGlyphRows;

// The dots of a glyph as 7 rows of '#' and '.'.
std::string picture(char c) {
  std::string out;
  for (int r = 0; r < kGlyphRows; ++r) {
    for (int col = 0; col < kGlyphColumns; ++col) out += glyphDot(glyphBits(c), col, r) ? '#' : '.';
    out += '\n';
  }
  return out;
}

TEST(BitmapFont, TheMinusIsTheMiddleRowAlone) {
  EXPECT_EQ(picture('-'), ".....\n.....\n.....\n#####\n.....\n.....\n.....\n");
}

TEST(BitmapFont, LIsTheLeftColumnAndTheBottomRow) {
  for (int r = 0; r < kGlyphRows; ++r)
    for (int c = 0; c < kGlyphColumns; ++c)
      EXPECT_EQ(glyphDot(glyphBits('L'), c, r), c == 0 || r == kGlyphRows - 1) << c << "," << r;
}

TEST(BitmapFont, TIsTheTopRowAndTheMiddleColumn) {
  for (int r = 0; r < kGlyphRows; ++r)
    for (int c = 0; c < kGlyphColumns; ++c)
      EXPECT_EQ(glyphDot(glyphBits('T'), c, r), r == 0 || c == 2) << c << "," << r;
}

TEST(BitmapFont, TheBitsArePackedAsDocumented) {
  // Row 0 of 'T' is 11111 in bits 0-4 of x; row 6 (column 2 only, 00100) in bits 10-14 of y.
  EXPECT_EQ(glyphBits('T').x & 0x1fu, 0x1fu);
  EXPECT_EQ((glyphBits('T').y >> 10) & 0x1fu, 0x04u);
  EXPECT_EQ(glyphBits(' '), glm::uvec2(0u));
}

TEST(BitmapFont, OutsideTheGlyphNothingIsSet) {
  for (char c : std::string("#ABCMW80"))
    for (auto [col, row] : {std::pair{-1, 0}, {5, 0}, {0, -1}, {0, 7}, {99, 99}})
      EXPECT_FALSE(glyphDot(glyphBits(c), col, row)) << c;
}

TEST(BitmapFont, LowerCaseIsUpperCaseAndTheUnknownIsAQuestionMark) {
  for (char c = 'a'; c <= 'z'; ++c) {
    EXPECT_TRUE(hasGlyph(c)) << c;
    EXPECT_EQ(glyphBits(c), glyphBits(static_cast<char>(c - 'a' + 'A'))) << c;
  }
  for (char c : std::string("@~{|\t\x01")) EXPECT_FALSE(hasGlyph(c));
  EXPECT_EQ(glyphBits('@'), glyphBits('?'));
  EXPECT_EQ(glyphBits('\x7f'), glyphBits('?'));
}

TEST(BitmapFont, NoTwoCharactersLookAlike) {
  const std::string drawn = " ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.,:;-+=/()%!?'<>_#";
  std::set<std::pair<unsigned, unsigned>> seen;
  for (char c : drawn) {
    EXPECT_TRUE(hasGlyph(c)) << c;
    const glm::uvec2 bits = glyphBits(c);
    EXPECT_TRUE(seen.insert({bits.x, bits.y}).second) << "'" << c << "' looks like another";
  }
}

}  // namespace
