// Where a text label's glyphs go (engine/passes/text_label.hpp), worked out
// by hand from the layout's rules: one font dot per 270 image rows (at
// least 1), a margin of 2 dots from the bottom-left corner, 6 × 8-dot cells after one dot of box
// margin, greedy wrap at spaces, words longer than a line cut, at most 240 glyphs.
#include <gtest/gtest.h>

#include <string>

#include "engine/passes/bitmap_font.hpp"
#include "engine/passes/text_label.hpp"

namespace {

using fovea::passes::layoutTextLabel;

TEST(TextLabelLayout, ShortTextAt720pIsOneLineOfTwoPixelDots) {
  const auto layout = layoutTextLabel("AB", {1280, 720});
  EXPECT_EQ(layout.dotPx, 2);  // 720 / 270 = 2.67
  // A box of (2·6 + 1) × 9 dots of 2 px, 4 px from the left and bottom edges.
  EXPECT_EQ(layout.originPx, glm::ivec2(4, 720 - 4 - 18));
  ASSERT_EQ(layout.lines.size(), 1u);
  EXPECT_EQ(layout.lines[0], "AB");
  EXPECT_EQ(layout.columns, 2);
  EXPECT_EQ(layout.boxPx, glm::ivec2((2 * 6 + 1) * 2, (1 * 8 + 1) * 2));
}

TEST(TextLabelLayout, At1080pADotIsFourPixels) {
  EXPECT_EQ(layoutTextLabel("A", {1920, 1080}).dotPx, 4);
  EXPECT_EQ(layoutTextLabel("A", {96, 54}).dotPx, 1);
}

TEST(TextLabelLayout, WrapsAtSpacesToTheImageWidth) {
  // 96 px: (96 - 2·2) / 1 = 92 dots, (92 - 1) / 6 = 15 columns.
  const auto layout = layoutTextLabel("no usable gaze: full quality", {96, 54});
  ASSERT_EQ(layout.lines.size(), 2u);
  EXPECT_EQ(layout.columns, 15);
  EXPECT_EQ(layout.lines[0], "no usable gaze:");
  EXPECT_EQ(layout.lines[1], "full quality   ");  // padded to the longest line
  EXPECT_EQ(layout.boxPx, glm::ivec2(15 * 6 + 1, 2 * 8 + 1));
  EXPECT_EQ(layout.originPx, glm::ivec2(2, 54 - 2 - 17));
}

TEST(TextLabelLayout, AWordLongerThanALineIsCut) {
  // 50 px: 46 dots, 7 columns.
  const auto layout = layoutTextLabel("ABCDEFGHIJ K", {50, 30});
  ASSERT_EQ(layout.lines.size(), 2u);
  EXPECT_EQ(layout.lines[0], "ABCDEFG");
  EXPECT_EQ(layout.lines[1], "HIJ K  ");
}

TEST(TextLabelLayout, RepeatedSpacesCollapseAndEmptyTextHasNoBox) {
  EXPECT_EQ(layoutTextLabel("A    B", {1280, 720}).lines.at(0), "A B");
  const auto empty = layoutTextLabel("   ", {1280, 720});
  EXPECT_TRUE(empty.lines.empty());
  EXPECT_EQ(empty.boxPx, glm::ivec2(0));
}

TEST(TextLabelLayout, ATinyImageStillGetsOneColumn) {
  const auto layout = layoutTextLabel("AB", {3, 3});
  EXPECT_EQ(layout.columns, 1);
  ASSERT_EQ(layout.lines.size(), 2u);
}

TEST(TextLabelLayout, NeverMoreThanTheShaderHoldsGlyphs) {
  const std::string text(1000, 'X');
  const auto layout = layoutTextLabel(text, {1920, 1080});
  EXPECT_LE(layout.lines.size() * static_cast<std::size_t>(layout.columns),
            static_cast<std::size_t>(fovea::passes::kMostLabelGlyphs));
  EXPECT_GT(layout.lines.size(), 1u);
}

TEST(TextLabelLayout, TheWalkViewsLabelsUseOnlyDrawnCharacters) {
  for (const char* text :
       {"no usable gaze, full quality: n = 32 everywhere at rate 2", "full mode: n = 64 everywhere",
        "AO off: no roi view (M)", "gaze: every tile at rate 1 (M: multirate)",
        "temporal accumulation off: no history (T)"})
    for (const char* c = text; *c; ++c) EXPECT_TRUE(fovea::passes::hasGlyph(*c)) << text;
}

}  // namespace
