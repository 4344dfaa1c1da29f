// Includes its sibling by a path relative to this folder.
#include "sibling.glsl"
float deepValue() { return siblingValue(); }
