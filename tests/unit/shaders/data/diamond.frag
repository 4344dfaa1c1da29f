#version 450 core
#include "left.glsl"
#include "right.glsl"
layout(location = 0) out vec4 color;
void main() { color = vec4(leftValue() + rightValue()); }
