// A text label over an image (engine/passes/text_label.hpp): the glyphs of
// bitmap_font.hpp, one font dot = dotPx pixels, white on a box that darkens
// the image under it; the rest of the image passes through unchanged.
#version 450 core
#include "foveation.glsl"

const int kMostLabelGlyphs = 240;  // TextLabelLayout's cap

layout(binding = 0) uniform sampler2D image;
layout(location = 0) out vec4 colour;
uniform uvec2 glyphs[kMostLabelGlyphs];  // row-major, `columns` a line
uniform int columns;
uniform int lines;
uniform int dotPx;
uniform ivec2 originPx;  // the box's top-left corner, top-left origin
uniform float heightPx;

// A glyph cell is 6 x 8 dots: 5 x 7 of glyph, a column and a row of gap;
// the box adds one dot of margin on its left and top.
bool glyphDotAt(ivec2 dot) {
  if (dot.x < 0 || dot.y < 0) return false;
  ivec2 cell = dot / ivec2(6, 8);
  ivec2 inCell = dot - cell * ivec2(6, 8);
  if (cell.x >= columns || cell.y >= lines || inCell.x >= 5 || inCell.y >= 7) return false;
  uvec2 bits = glyphs[cell.y * columns + cell.x];
  uint row = inCell.y < 4 ? bits.x >> uint(5 * inCell.y) : bits.y >> uint(5 * (inCell.y - 4));
  return ((row >> uint(4 - inCell.x)) & 1u) != 0u;
}

void main() {
  vec4 base = texelFetch(image, ivec2(gl_FragCoord.xy), 0);
  ivec2 p = topLeftPixel(gl_FragCoord, heightPx) - originPx;
  ivec2 box = ivec2(columns * 6 + 1, lines * 8 + 1) * dotPx;
  if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, box))) {
    colour = base;
    return;
  }
  colour = glyphDotAt(p / dotPx - ivec2(1)) ? vec4(1.0) : vec4(base.rgb * 0.25, 1.0);
}
