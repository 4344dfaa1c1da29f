#include "engine/passes/text_label.hpp"

#include <algorithm>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/passes/bitmap_font.hpp"

namespace fovea::passes {
namespace {

constexpr int kCellDots = 6;      // a glyph's 5 columns and a gap
constexpr int kLineDots = 8;      // a glyph's 7 rows and a gap
constexpr int kRowsPerDot = 270;  // one font dot per 270 image rows: 2 px at 720p, 4 at 1080p

// Greedy word wrap at spaces; a word longer than a line is cut across lines.
std::vector<std::string> wrap(std::string_view text, std::size_t columns) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t at = 0;
  while (at < text.size()) {
    while (at < text.size() && text[at] == ' ') ++at;
    std::size_t end = text.find(' ', at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view word = text.substr(at, end - at);
    at = end;
    if (word.empty()) break;
    if (!line.empty() && line.size() + 1 + word.size() > columns) {
      lines.push_back(line);
      line.clear();
    }
    while (word.size() > columns) {
      if (!line.empty()) lines.push_back(line);
      lines.emplace_back(word.substr(0, columns));
      line.clear();
      word.remove_prefix(columns);
    }
    if (!line.empty()) line += ' ';
    line += word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

TextLabelLayout layoutTextLabel(std::string_view text, glm::ivec2 imageSizePx) {
  TextLabelLayout layout;
  layout.dotPx = std::max(1, imageSizePx.y / kRowsPerDot);
  const int marginPx = 2 * layout.dotPx;
  const int widthDots = (imageSizePx.x - 2 * marginPx) / layout.dotPx;
  const int columns = std::clamp((widthDots - 1) / kCellDots, 1, kMostLabelGlyphs);
  layout.lines = wrap(text, static_cast<std::size_t>(columns));
  if (layout.lines.empty()) return layout;
  std::size_t longest = 0;
  for (const auto& line : layout.lines) longest = std::max(longest, line.size());
  layout.columns = static_cast<int>(longest);
  const std::size_t mostLines = static_cast<std::size_t>(kMostLabelGlyphs / layout.columns);
  if (layout.lines.size() > mostLines) layout.lines.resize(mostLines);
  for (auto& line : layout.lines) line.resize(longest, ' ');
  layout.boxPx = glm::ivec2(layout.columns * kCellDots + 1,
                            static_cast<int>(layout.lines.size()) * kLineDots + 1) *
                 layout.dotPx;
  // The bottom-left corner: the window's HUD sits at the top left.
  layout.originPx = glm::ivec2(marginPx, imageSizePx.y - marginPx - layout.boxPx.y);
  return layout;
}

gpu::ShaderProgramDesc textLabelProgram() {
  return gpu::fullscreenProgram("text_label", "foveation/text_label.frag");
}

namespace {
struct Filter {
  graph::Texture input, output;
};
}  // namespace

core::Result<graph::Texture> addTextLabelPass(graph::RenderGraph& graph,
                                              gpu::ShaderLibrary& shaders, graph::Texture image,
                                              std::string_view text) {
  const TextLabelLayout layout = layoutTextLabel(text, graph.outputSize());
  if (layout.lines.empty()) return image;
  std::vector<glm::uvec2> glyphs;
  for (const auto& line : layout.lines)
    for (char c : line) glyphs.push_back(glyphBits(c));
  auto program = shaders.program(textLabelProgram());
  if (!program) return std::unexpected(program.error());
  return graph
      .addPass<Filter>(
          "text label", graph::PassKind::debugView,
          [&](graph::PassBuilder& b, Filter& d) {
            d.input = b.read(image, {.outputSize = true});
            d.output = b.write(
                b.create("labelled", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
          },
          [program = *program, layout, glyphs = std::move(glyphs)](const Filter& d,
                                                                   graph::PassResources& r) {
            r.framebuffer({d.output}).bind();
            glBindTextureUnit(0, r.texture(d.input).id());
            program->set("glyphs", std::span<const glm::uvec2>(glyphs));
            program->set("columns", layout.columns);
            program->set("lines", static_cast<int>(layout.lines.size()));
            program->set("dotPx", layout.dotPx);
            program->set("originPx", layout.originPx);
            program->set("heightPx", static_cast<float>(r.size(d.output).y));
            program->use();
            r.drawFullscreenTriangle();
          })
      .output;
}

}  // namespace fovea::passes
