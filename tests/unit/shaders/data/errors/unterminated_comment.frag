#version 450 core
#include "open_comment.glsl"
void main() {}
