// What the debug views show when a frame has no data of their own
// (game/walk_views.hpp): the uniform sample counts, the uniform rate tiles
// and the uniform colour, read back value by value; and the text label over
// an image, against a rasterisation of the font here on the CPU.
#include <gtest/gtest.h>

#include <cstring>

#include "engine/gpu/readback.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/passes/bitmap_font.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/text_label.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::passes {
namespace {

class ViewFallbacks : public ::testing::Test {
 protected:
  gpu::ShaderLibrary shaders;
  graph::Executor executor{test::glContext().info()};

  // RGBA8 rows top first.
  std::vector<std::uint8_t> run(graph::RenderGraph& frame, graph::Texture shown) {
    frame.markOutput(shown);
    EXPECT_TRUE(frame.compile(executor.limits()));
    EXPECT_TRUE(frame.execute(executor));
    return gpu::readRgba8(frame.outputTexture(shown), gpu::RowOrder::topFirst);
  }
};

TEST_F(ViewFallbacks, UniformSampleCountsHoldTheCountInEveryPixel) {
  graph::RenderGraph frame({37, 21});
  auto counts = addUniformSampleCountPass(frame, 17);
  ASSERT_TRUE(counts) << counts.error().message;
  frame.markOutput(*counts);
  ASSERT_TRUE(frame.compile(executor.limits()));
  ASSERT_TRUE(frame.execute(executor));
  const auto bytes = frame.outputTexture(*counts).readBytes();
  ASSERT_EQ(bytes.size(), 37u * 21u * 4u);
  int wrong = 0;
  for (std::size_t i = 0; i < bytes.size(); i += 4) {
    std::uint32_t n;
    std::memcpy(&n, &bytes[i], 4);
    wrong += n != 17u;
  }
  EXPECT_EQ(wrong, 0);
}

TEST_F(ViewFallbacks, UniformRateTilesShowEveryTileAtRateOne) {
  graph::RenderGraph frame({40, 24});
  auto tiles = addUniformRateTilesPass(frame, 1);
  ASSERT_TRUE(tiles) << tiles.error().message;
  auto view = addAoRateTileViewPass(frame, shaders, *tiles, 16);
  ASSERT_TRUE(view) << view.error().message;
  const auto rgba = run(frame, *view);
  // Rate 1 is red (0.85, 0.15, 0.1); the first row and column of each
  // 16 x 16 tile (top-left origin) are drawn at half brightness.
  int wrong = 0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 40; ++x) {
      const float k = (x % 16 == 0 || y % 16 == 0) ? 0.5f : 1.0f;
      const std::uint8_t* p = &rgba[(static_cast<std::size_t>(y) * 40 + x) * 4];
      wrong += std::abs(p[0] - std::lround(0.85f * k * 255)) > 1 ||
               std::abs(p[1] - std::lround(0.15f * k * 255)) > 1 ||
               std::abs(p[2] - std::lround(0.1f * k * 255)) > 1;
    }
  EXPECT_EQ(wrong, 0);
}

TEST_F(ViewFallbacks, BadUniformValuesAreRefused) {
  graph::RenderGraph frame({8, 8});
  auto counts = addUniformSampleCountPass(frame, -1);
  ASSERT_FALSE(counts);
  EXPECT_NE(counts.error().message.find("-1"), std::string::npos);
  auto tiles = addUniformRateTilesPass(frame, 3);
  ASSERT_FALSE(tiles);
  EXPECT_NE(tiles.error().message.find("expected 1, 2 or 4"), std::string::npos);
}

// The label over a grey image: inside its box a glyph dot is white and the
// rest is the image at a quarter; outside the box the image is unchanged.
void checkLabel(const std::vector<std::uint8_t>& rgba, glm::ivec2 size, const std::string& text,
                int grey) {
  const TextLabelLayout layout = layoutTextLabel(text, size);
  ASSERT_FALSE(layout.lines.empty());
  const int dimmed = static_cast<int>(std::lround(grey / 255.0 * 0.25 * 255.0));
  int wrong = 0, dots = 0;
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const glm::ivec2 p = glm::ivec2(x, y) - layout.originPx;
      int expected = grey;
      if (p.x >= 0 && p.y >= 0 && p.x < layout.boxPx.x && p.y < layout.boxPx.y) {
        const glm::ivec2 dot = p / layout.dotPx - 1;
        bool on = false;
        if (dot.x >= 0 && dot.y >= 0) {
          const int line = dot.y / 8, column = dot.x / 6;
          if (line < static_cast<int>(layout.lines.size()) && column < layout.columns)
            on = glyphDot(glyphBits(layout.lines[line][column]), dot.x % 6, dot.y % 8);
        }
        expected = on ? 255 : dimmed;
        dots += on;
      }
      const std::uint8_t* px = &rgba[(static_cast<std::size_t>(y) * size.x + x) * 4];
      wrong += std::abs(px[0] - expected) > 1 || std::abs(px[1] - expected) > 1 ||
               std::abs(px[2] - expected) > 1;
    }
  EXPECT_EQ(wrong, 0) << text << " at " << size.x << "x" << size.y;
  EXPECT_GT(dots, 0);
}

TEST_F(ViewFallbacks, TheLabelIsTheFontsGlyphsOnADimmedBox) {
  for (const glm::ivec2 size : {glm::ivec2(96, 54), glm::ivec2(640, 360)}) {
    const std::string text = "no usable gaze: full quality, n = 32";
    graph::RenderGraph frame(size);
    auto grey = addUniformColourPass(frame, glm::vec4(glm::vec3(100.0f / 255.0f), 1.0f));
    ASSERT_TRUE(grey);
    auto labelled = addTextLabelPass(frame, shaders, *grey, text);
    ASSERT_TRUE(labelled) << labelled.error().message;
    checkLabel(run(frame, *labelled), size, text, 100);
  }
}

TEST_F(ViewFallbacks, AnEmptyLabelAddsNoPass) {
  graph::RenderGraph frame({16, 16});
  auto grey = addUniformColourPass(frame, glm::vec4(0.5f));
  ASSERT_TRUE(grey);
  auto labelled = addTextLabelPass(frame, shaders, *grey, "");
  ASSERT_TRUE(labelled);
  EXPECT_EQ(*labelled, *grey);
}

}  // namespace
}  // namespace fovea::passes
