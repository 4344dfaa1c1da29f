#pragma once
// A text label drawn over an image by the GPU (bitmap_font.hpp's glyphs), so
// that a debug view can say in the picture what it shows: "gaze lost: full
// quality", "AO off". The label sits in the bottom-left corner (the
// window's HUD is at the top left), wrapped at
// spaces to the image's width, its dots scaled with the image's height.
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/program.hpp"
#include "engine/graph/render_graph.hpp"

namespace fovea::passes {

// Where the label's glyphs go. The box is (columns·6 + 1) × (lines·8 + 1)
// font dots of dotPx pixels from originPx (top-left origin); each glyph
// cell is 6 × 8 dots (5 × 7 of glyph), after one dot of margin.
struct TextLabelLayout {
  std::vector<std::string> lines;  // each padded with spaces to `columns`
  int columns = 0;
  int dotPx = 1;
  glm::ivec2 originPx{0};
  glm::ivec2 boxPx{0};
};
inline constexpr int kMostLabelGlyphs = 240;  // lines × columns; text past it is cut

TextLabelLayout layoutTextLabel(std::string_view text, glm::ivec2 imageSizePx);

gpu::ShaderProgramDesc textLabelProgram();

// image: RGBA8 at the output size. Empty text adds no pass.
core::Result<graph::Texture> addTextLabelPass(graph::RenderGraph& graph,
                                              gpu::ShaderLibrary& shaders, graph::Texture image,
                                              std::string_view text);

}  // namespace fovea::passes
