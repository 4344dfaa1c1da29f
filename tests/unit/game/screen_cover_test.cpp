// game/screen_cover: the share of the window under the HUD's windows, their
// union clipped to the screen (areas worked out by hand below).
#include "game/screen_cover.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fovea::game {
namespace {

ScreenRect rect(double x0, double y0, double x1, double y1) {
  return {.name = "w", .minPx = {x0, y0}, .maxPx = {x1, y1}};
}

TEST(ScreenCover, OneWindowIsItsAreaOverTheScreens) {
  const std::vector<ScreenRect> one = {rect(8, 8, 248, 143)};  // 240 x 135
  EXPECT_DOUBLE_EQ(coveredShare(one, {960, 540}), 240.0 * 135.0 / (960.0 * 540.0));
  EXPECT_DOUBLE_EQ(coveredShare({}, {960, 540}), 0.0);
}

TEST(ScreenCover, OverlapsCountOnce) {
  // 100 x 100 and 100 x 100 overlapping in 50 x 50: 17,500 px.
  const std::vector<ScreenRect> two = {rect(0, 0, 100, 100), rect(50, 50, 150, 150)};
  EXPECT_DOUBLE_EQ(coveredShare(two, {200, 200}), 17500.0 / 40000.0);
  // One inside the other: the outer one's area.
  const std::vector<ScreenRect> nested = {rect(10, 10, 90, 90), rect(20, 20, 30, 30)};
  EXPECT_DOUBLE_EQ(coveredShare(nested, {100, 100}), 0.64);
  // Two in one column with a gap between them: both, not the span.
  const std::vector<ScreenRect> stacked = {rect(0, 0, 10, 10), rect(0, 20, 10, 30)};
  EXPECT_DOUBLE_EQ(coveredShare(stacked, {100, 100}), 0.02);
}

TEST(ScreenCover, WindowsAreClippedToTheScreen) {
  // Half off the right edge: 50 x 100 of it is on screen.
  const std::vector<ScreenRect> off = {rect(150, 0, 250, 100), rect(-10, -10, -1, -1)};
  EXPECT_DOUBLE_EQ(coveredShare(off, {200, 100}), 0.25);
  EXPECT_DOUBLE_EQ(coveredShare(off, {0, 0}), 0.0);  // a minimised window
}

TEST(ScreenCover, DescriptionNamesEachWindow) {
  const std::vector<ScreenRect> two = {{.name = "fovea-walk", .minPx = {8, 6}, .maxPx = {58, 31}},
                                       {.name = "help", .minPx = {0, 0}, .maxPx = {0, 0}}};
  EXPECT_EQ(describeCover(two, {100, 50}),
            "25.0 % of 100x50 (fovea-walk at 8,6 size 50x25, help at 0,0 size 0x0)");
}

}  // namespace
}  // namespace fovea::game
