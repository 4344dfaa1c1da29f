#version 450
float f() { return 0.0; }
