// The foundation's demo frame: a few spheres and a box on a floor, ray
// marched against signed distance functions, with sky light and ambient
// occlusion from the distance field. Writes linear HDR colour.
#version 450 core
#include "common.glsl"

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;

uniform vec2 resolution;

float sphere(vec3 p, vec3 centre, float radius) { return length(p - centre) - radius; }
float box(vec3 p, vec3 centre, vec3 halfSize) {
  vec3 q = abs(p - centre) - halfSize;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

float scene(vec3 p) {
  float d = p.y;  // the floor
  d = min(d, sphere(p, vec3(-1.2, 0.6, 0.0), 0.6));
  d = min(d, sphere(p, vec3(0.3, 0.35, 0.6), 0.35));
  d = min(d, box(p, vec3(1.3, 0.5, -0.4), vec3(0.5)));
  d = min(d, box(p, vec3(0.0, 1.0, -2.0), vec3(3.0, 1.0, 0.1)));  // a back wall
  return d;
}

vec3 normalAt(vec3 p) {
  const vec2 e = vec2(1e-3, 0.0);
  return normalize(vec3(scene(p + e.xyy) - scene(p - e.xyy), scene(p + e.yxy) - scene(p - e.yxy),
                        scene(p + e.yyx) - scene(p - e.yyx)));
}

// Occlusion from the distance field: how much closer the surface is than it
// would be in open space, at five steps along the normal.
float ambientOcclusion(vec3 p, vec3 n) {
  float occlusion = 0.0;
  float weight = 1.0;
  for (int i = 1; i <= 5; ++i) {
    float h = 0.08 * float(i);
    occlusion += weight * (h - scene(p + n * h));
    weight *= 0.6;
  }
  return saturate(1.0 - 2.5 * occlusion);
}

void main() {
  vec2 ndc = uv * 2.0 - 1.0;
  vec3 eye = vec3(0.0, 1.4, 4.2);
  vec3 forward = normalize(vec3(0.0, 0.5, 0.0) - eye);
  vec3 right = normalize(cross(forward, vec3(0.0, 1.0, 0.0)));
  vec3 up = cross(right, forward);
  float aspect = resolution.x / resolution.y;
  vec3 ray = normalize(forward * 1.8 + right * ndc.x * aspect + up * ndc.y);

  float t = 0.0;
  bool hit = false;
  for (int i = 0; i < 128 && t < 30.0; ++i) {
    float d = scene(eye + ray * t);
    if (d < 1e-4 * (1.0 + t)) {
      hit = true;
      break;
    }
    t += d;
  }
  vec3 sky = mix(vec3(0.55, 0.65, 0.8), vec3(0.2, 0.3, 0.55), saturate(ray.y));
  if (!hit) {
    colour = vec4(sky, 1.0);
    return;
  }
  vec3 p = eye + ray * t;
  vec3 n = normalAt(p);
  vec3 sun = normalize(vec3(0.6, 0.9, 0.4));
  vec3 albedo = p.y < 1e-3 ? mix(vec3(0.35), vec3(0.7), mod(floor(p.x) + floor(p.z), 2.0))
                           : vec3(0.8, 0.55, 0.35);
  float diffuse = max(dot(n, sun), 0.0);
  float ao = ambientOcclusion(p, n);
  vec3 lit = albedo * (0.35 * ao * vec3(0.6, 0.7, 0.9) + 1.1 * diffuse * vec3(1.0, 0.95, 0.85));
  colour = vec4(mix(lit, sky, saturate(t / 30.0)), 1.0);
}
