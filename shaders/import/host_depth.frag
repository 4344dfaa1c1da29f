// Converts a host engine's depth buffer into fovea's convention: reversed Z
// with an infinite far plane, depth = near / (−z_view) (1 at the near plane,
// 0 at infinity and for sky). Written through gl_FragDepth into DEPTH32F.
#version 450 core

layout(binding = 0) uniform sampler2D hostDepth;
uniform int convention;  // 0: standard GL (NDC z in [−1, 1]), 1: zero-to-one, 2: reversed infinite
uniform float nearM;
uniform float farM;

void main() {
  float d = texelFetch(hostDepth, ivec2(gl_FragCoord.xy), 0).r;
  float reversed;
  if (convention == 2) {
    reversed = d;
  } else if (d >= 1.0) {
    reversed = 0.0;  // the far plane: nothing drawn there, treat as sky
  } else {
    // −z_view from the depth of a perspective projection with near n, far f.
    float n = nearM, f = farM;
    float distance = convention == 0 ? 2.0 * n * f / ((f + n) - (2.0 * d - 1.0) * (f - n))
                                     : n * f / (f - d * (f - n));
    reversed = n / max(distance, n);
  }
  gl_FragDepth = reversed;
}
