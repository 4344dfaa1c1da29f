#version 450 core
#include "nested/deep.glsl"
layout(location = 0) out vec4 color;
void main() { color = vec4(deepValue()); }
