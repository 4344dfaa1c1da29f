// An integer pattern for the render-graph tests: every pixel gets a value
// that depends on both coordinates, so a shifted or flipped read shows up.
// The gpu tests recompute it in C++ and compare every pixel.
#ifndef FOVEA_TEST_PATTERN_GLSL
#define FOVEA_TEST_PATTERN_GLSL

uint testPattern(uvec2 p) { return (p.x * 31u + p.y * 17u) ^ (p.x << 3u); }

#endif
