/* A block comment
   over two lines */
// and a line comment

#version 450
void main() { gl_Position = vec4(0.0); }
