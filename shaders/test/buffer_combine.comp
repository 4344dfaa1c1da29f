// Render-graph buffer test: reads two SSBOs a pass before wrote or the graph
// uploaded, and writes 3 * written + uploaded into a third.
#version 450 core
layout(local_size_x = 64) in;

layout(std430, binding = 0) readonly buffer Written { uint written[]; };
layout(std430, binding = 1) readonly buffer Uploaded { uint uploaded[]; };
layout(std430, binding = 2) writeonly buffer Combined { uint combined[]; };

uniform uint count;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  combined[i] = written[i] * 3u + uploaded[i];
}
