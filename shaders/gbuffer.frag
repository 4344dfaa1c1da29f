// G-buffer fragment stage. Targets (engine/passes/gbuffer.hpp): 0 normals
// (RG16F octahedral, view space), 1 albedo (sRGB), 2 specular colour (sRGB)
// with log2(shininess)/11 in alpha. Depth comes from the rasteriser.
// Variants: ALBEDO writes target 1, SPECULAR (with ALBEDO) target 2; without
// them only normals are written (an AO-only frame). TEXTURED multiplies the
// diffuse colour by the base-colour texture.
#version 450 core

#include "octahedral.glsl"

layout(location = 0) in vec3 viewPosition;
layout(location = 1) in vec3 viewNormal;
layout(location = 2) in vec2 uv;

#ifdef ALBEDO
uniform vec3 diffuseColor;
layout(location = 1) out vec4 outAlbedo;
#ifdef TEXTURED
layout(binding = 0) uniform sampler2D diffuseMap;
#endif
#endif
#ifdef SPECULAR
uniform vec3 specularColor;
uniform float shininessEncoded;
layout(location = 2) out vec4 outSpecular;
#endif

layout(location = 0) out vec2 outNormal;

bool usable(vec3 v) {
  float l2 = dot(v, v);
  return l2 > 1e-24 && !isinf(l2) && !isnan(l2);
}

void main() {
  vec3 n = viewNormal;
  if (usable(n)) {
    // Back faces (two-sided drawing) shade with the side the camera sees.
    if (!gl_FrontFacing) n = -n;
  } else {
    // A zero-length or broken vertex normal: the triangle's own normal. In
    // window coordinates (x right, y up) this cross product faces the camera.
    n = cross(dFdx(viewPosition), dFdy(viewPosition));
    if (!usable(n)) n = vec3(0.0, 0.0, 1.0);
  }
  // Interpolated normals are not unit length; octahedralEncode does not need
  // them to be, but normalising first keeps huge or tiny ones away from its
  // finiteness check.
  outNormal = octahedralEncode(n * inversesqrt(max(dot(n, n), 1e-30)));

#ifdef ALBEDO
  vec3 albedo = diffuseColor;
#ifdef TEXTURED
  albedo *= texture(diffuseMap, uv).rgb;
#endif
  outAlbedo = vec4(clamp(albedo, 0.0, 1.0), 1.0);
#endif
#ifdef SPECULAR
  outSpecular = vec4(clamp(specularColor, 0.0, 1.0), clamp(shininessEncoded, 0.0, 1.0));
#endif
}
