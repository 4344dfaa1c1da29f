#include "base.glsl"
float leftValue() { return baseValue(); }
