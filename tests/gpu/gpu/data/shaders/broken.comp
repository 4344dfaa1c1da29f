#version 450 core
#include "broken_helper.glsl"
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { float value; };
void main() { value = helperValue(); }
