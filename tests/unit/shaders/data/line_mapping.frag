// Line 1 of the top-level file.
#version 450 core
#include "left.glsl"
#include "nested/marker.glsl"
#include "base.glsl"
layout(location = 0) out vec4 color;
void main() {
  color = vec4(ERROR_MARKER_IN_MAIN);
}
