#version 450 core
// Declares a function it never defines: compiles, fails to link.
float missingFunction();
layout(local_size_x = 1) in;
layout(std430, binding = 0) buffer Out { float value; };
void main() { value = missingFunction(); }
