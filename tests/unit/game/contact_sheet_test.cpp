#include "game/contact_sheet.hpp"

#include <gtest/gtest.h>

using namespace fovea;
using namespace fovea::game;

namespace {

image::Image8 filled(int width, int height, std::uint8_t value) {
  return {width, height, 1,
          std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, value)};
}

}  // namespace

TEST(ContactSheet, ShrinkIsTheSmallestWholeFactorThatFits) {
  EXPECT_EQ(contactSheetShrink(640, 640), 1);
  EXPECT_EQ(contactSheetShrink(96, 640), 1);
  EXPECT_EQ(contactSheetShrink(1280, 640), 2);
  EXPECT_EQ(contactSheetShrink(1281, 640), 3);
  EXPECT_EQ(contactSheetShrink(1920, 640), 3);
}

TEST(ContactSheet, BoxAverageRoundsEachBlocksMeanAndDropsPartialBlocks) {
  // 5 x 2, one channel, shrunk by 2: blocks {0,1,10,11} and {2,3,12,13}; column 4 dropped.
  const image::Image8 in{5, 2, 1, {0, 1, 2, 3, 200, 10, 11, 12, 13, 200}};
  const image::Image8 out = shrinkByBoxAverage(in, 2);
  EXPECT_EQ(out.width, 2);
  EXPECT_EQ(out.height, 1);
  EXPECT_EQ(out.channels, 1);
  // (0 + 1 + 10 + 11) / 4 = 5.5 -> 6; (2 + 3 + 12 + 13) / 4 = 7.5 -> 8.
  EXPECT_EQ(out.pixels, (std::vector<std::uint8_t>{6, 8}));
}

TEST(ContactSheet, BoxAverageKeepsChannelsApart) {
  // 2 x 2 RGBA: red 255 in two pixels, green 255 in one, alpha 255 everywhere.
  const image::Image8 in{2, 2, 4, {255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 0, 255}};
  const image::Image8 out = shrinkByBoxAverage(in, 2);
  ASSERT_EQ(out.pixels.size(), 4u);
  EXPECT_EQ(out.pixels, (std::vector<std::uint8_t>{128, 64, 0, 255}));
}

TEST(ContactSheet, TilesSitInAGridWithGreyGaps) {
  // Two rows of two 2 x 1 tiles, gap 1: a 7 x 5 sheet.
  const std::vector<std::vector<image::Image8>> rows = {{filled(2, 1, 10), filled(2, 1, 20)},
                                                        {filled(2, 1, 30), filled(2, 1, 40)}};
  auto sheet = composeContactSheet(rows, 1);
  ASSERT_TRUE(sheet) << sheet.error().message;
  EXPECT_EQ(sheet->width, 7);
  EXPECT_EQ(sheet->height, 5);
  const std::uint8_t g = kContactSheetGapGrey;
  EXPECT_EQ(sheet->pixels, (std::vector<std::uint8_t>{g, g,  g,  g, g,  g,  g,  //
                                                      g, 10, 10, g, 20, 20, g,  //
                                                      g, g,  g,  g, g,  g,  g,  //
                                                      g, 30, 30, g, 40, 40, g,  //
                                                      g, g,  g,  g, g,  g,  g}));
}

TEST(ContactSheet, RgbaGapIsOpaque) {
  const image::Image8 tile{1, 1, 4, {1, 2, 3, 4}};
  auto sheet = composeContactSheet({{tile}}, 1);
  ASSERT_TRUE(sheet) << sheet.error().message;
  ASSERT_EQ(sheet->pixels.size(), 3u * 3u * 4u);
  const std::size_t centre = (1 * 3 + 1) * 4;
  EXPECT_EQ(
      std::vector<std::uint8_t>(sheet->pixels.begin() + centre, sheet->pixels.begin() + centre + 4),
      (std::vector<std::uint8_t>{1, 2, 3, 4}));  // the tile, its own alpha kept
  EXPECT_EQ(sheet->pixels[0], kContactSheetGapGrey);
  EXPECT_EQ(sheet->pixels[3], 255);
}

TEST(ContactSheet, MismatchedTilesAreRefusedByName) {
  auto ragged = composeContactSheet({{filled(2, 1, 0), filled(2, 1, 0)}, {filled(2, 1, 0)}}, 1);
  ASSERT_FALSE(ragged);
  EXPECT_EQ(ragged.error().message, "contact sheet: row 1 has 1 tiles, expected 2 like row 0");
  auto sized = composeContactSheet({{filled(2, 1, 0), filled(3, 1, 0)}}, 1);
  ASSERT_FALSE(sized);
  EXPECT_EQ(sized.error().message,
            "contact sheet: tile (row 0, column 1) is 3x1 with 1 channels, expected 2x1 with 1 "
            "channels like the first tile");
  auto empty = composeContactSheet({}, 1);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.error().message.find("no tiles"), std::string::npos);
}
