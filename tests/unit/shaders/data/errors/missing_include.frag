#version 450 core
// the next include names a file that does not exist
#include "no_such_file.glsl"
void main() {}
