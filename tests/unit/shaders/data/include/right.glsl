#include "base.glsl"
float rightValue() { return baseValue() * 2.0; }
