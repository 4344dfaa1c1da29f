#version 450 core
#include "has_version.glsl"
void main() {}
