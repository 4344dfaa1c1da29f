// G-buffer vertex stage: view-space position and normal for the fragment
// stage; attribute locations as render::GpuMesh binds them.
#version 450 core

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 texcoord;

uniform mat4 modelView;
uniform mat4 normalMatrix;  // upper 3x3: inverse transpose of modelView
uniform mat4 projection;

layout(location = 0) out vec3 viewPosition;
layout(location = 1) out vec3 viewNormal;
layout(location = 2) out vec2 uv;

void main() {
  vec4 p = modelView * vec4(position, 1.0);
  viewPosition = p.xyz;
  viewNormal = mat3(normalMatrix) * normal;
  uv = texcoord;
  gl_Position = projection * p;
}
