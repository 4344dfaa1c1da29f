#version 450 core
#include <base.glsl>
void main() {}
