#version 450 core
#include "helper.glsl"
void main() {}
