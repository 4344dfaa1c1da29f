// Writes N(E) per pixel into an R32UI target: the gpu test compares it with
// the CPU integer for integer, and the "samples" debug view colours it.
// The target may be a tile of the display: tileOriginPx is its top-left
// pixel and displayHeightPx the display's full render height.
#version 450 core
#include "foveation.glsl"

layout(location = 0) out uint samples;
uniform ivec2 tileOriginPx;
uniform float tileHeightPx;

void main() {
  ivec2 pixel = tileOriginPx + topLeftPixel(gl_FragCoord, tileHeightPx);
  samples = uint(foveatedSampleCount(pixel));
}
