// base: included by both left.glsl and right.glsl (the diamond's bottom)
float baseValue() { return 1.0; }
