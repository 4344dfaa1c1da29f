// Octahedral encoding of unit vectors (Cigolle et al. 2014, "A Survey of
// Efficient Representations for Independent Unit Vectors"): the sphere is
// projected onto the octahedron |x|+|y|+|z| = 1 and the lower half folded
// over the upper one, giving two numbers in [-1, 1]. Stored in RG16F the
// round-trip error stays under 0.1° (tests/unit/reference measures it).
// The C++ twin is engine/reference/octahedral.cpp; keep the two identical.
#ifndef FOVEA_OCTAHEDRAL_GLSL
#define FOVEA_OCTAHEDRAL_GLSL

// sign() with +1 for 0: plain sign(0) = 0 would fold the equator onto the pole.
vec2 octahedralSignNotZero(vec2 v) {
  return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
}

// Any non-zero vector (it need not be unit length). A zero or non-finite
// vector encodes as (0, 0), which decodes to +Z (facing the camera in view
// space), so a broken mesh normal never becomes NaN in the G-buffer.
vec2 octahedralEncode(vec3 n) {
  float l1 = abs(n.x) + abs(n.y) + abs(n.z);
  if (!(l1 > 1e-30) || isinf(l1)) return vec2(0.0);
  vec2 p = n.xy / l1;
  if (n.z < 0.0) p = (1.0 - abs(p.yx)) * octahedralSignNotZero(p);
  return p;
}

// Returns a unit vector for any input in [-1, 1]² (values outside are clamped).
vec3 octahedralDecode(vec2 e) {
  e = clamp(e, vec2(-1.0), vec2(1.0));
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  // Unfold the lower half: t > 0 only where z < 0.
  float t = max(-n.z, 0.0);
  n.xy += vec2(n.x >= 0.0 ? -t : t, n.y >= 0.0 ? -t : t);
  return normalize(n);  // |n| >= 1/sqrt(3) on the octahedron: never 0
}

#endif  // FOVEA_OCTAHEDRAL_GLSL
