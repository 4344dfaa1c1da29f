// a -> b -> a
#include "cycle_b.glsl"
