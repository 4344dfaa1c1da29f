#version 450 core
/* #include "no_such_file.glsl" is inside a comment
#include "no_such_file.glsl" */
// #include "no_such_file.glsl"
void main() {}
