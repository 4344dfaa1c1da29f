// One triangle that covers the whole viewport, drawn with
// glDrawArrays(GL_TRIANGLES, 0, 3) and no vertex buffer: gl_VertexID 0, 1, 2
// become clip positions (-1,-1), (3,-1), (-1,3). The part outside the screen
// is clipped, which is cheaper than two triangles sharing a diagonal.
#version 450 core

// Texture coordinates: (0,0) at the bottom-left pixel corner, (1,1) at the
// top-right, as GL samples textures.
layout(location = 0) out vec2 uv;

void main() {
  vec2 corner = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  uv = corner;
  gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
