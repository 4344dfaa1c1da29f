// Render-graph test, pass 1: writes testPattern(pixel) into an R32UI target.
#version 450 core
#include "test_pattern.glsl"

layout(location = 0) out uint value;

void main() { value = testPattern(uvec2(gl_FragCoord.xy)); }
