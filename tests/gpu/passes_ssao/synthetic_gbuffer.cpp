#include "tests/gpu/passes_ssao/synthetic_gbuffer.hpp"

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/reference/octahedral.hpp"
#include "engine/scene/camera.hpp"

namespace fovea::test {
namespace {

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  glm::dvec3 normal{0, 0, 1};
};

void hitPlane(const Plane& p, const glm::dvec3& o, const glm::dvec3& d, Hit& hit) {
  const double denom = glm::dot(d, p.normal);
  if (denom >= 0.0) return;  // seen from behind or edge-on
  const double t = glm::dot(p.point - o, p.normal) / denom;
  if (t > 0.0 && t < hit.t) hit = {t, p.normal};
}

void hitBox(const Box& b, const glm::dvec3& o, const glm::dvec3& d, Hit& hit) {
  double tNear = -std::numeric_limits<double>::infinity(), tFar = -tNear;
  int axis = 0;
  for (int a = 0; a < 3; ++a) {
    if (d[a] == 0.0) {
      if (o[a] < b.min[a] || o[a] > b.max[a]) return;
      continue;
    }
    double t0 = (b.min[a] - o[a]) / d[a], t1 = (b.max[a] - o[a]) / d[a];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > tNear) tNear = t0, axis = a;
    tFar = std::min(tFar, t1);
  }
  if (tNear > tFar || tNear <= 0.0 || tNear >= hit.t) return;
  glm::dvec3 n(0.0);
  n[axis] = d[axis] > 0.0 ? -1.0 : 1.0;
  hit = {tNear, n};
}

void hitSphere(const Sphere& s, const glm::dvec3& o, const glm::dvec3& d, Hit& hit) {
  const glm::dvec3 oc = o - s.centre;
  const double b = glm::dot(oc, d), c = glm::dot(oc, oc) - s.radius * s.radius;
  const double disc = b * b - c;  // d is unit length
  if (disc < 0.0) return;
  const double t = -b - std::sqrt(disc);
  if (t > 0.0 && t < hit.t) hit = {t, glm::normalize(o + t * d - s.centre)};
}

}  // namespace

SyntheticGBuffer rayCast(const SyntheticScene& scene, glm::ivec2 size) {
  SyntheticGBuffer g;
  g.size = size;
  const double aspect = static_cast<double>(size.x) / size.y;
  g.projection = scene::reversedZInfinitePerspective(static_cast<float>(scene.verticalFovRad),
                                                     static_cast<float>(aspect), scene.nearM);
  const glm::dmat4 view = glm::lookAt(scene.eye, scene.target, glm::dvec3(0, 1, 0));
  const glm::dmat3 worldFromViewRotation = glm::transpose(glm::dmat3(view));
  const double near = g.projection[3][2];
  const auto pixels = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  g.depth.assign(pixels, 0.0f);
  g.encodedNormals.assign(pixels, glm::vec2(0.0f));
  g.normals.assign(pixels, glm::vec3(0, 0, 1));
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const double ndcX = (x + 0.5) / size.x * 2.0 - 1.0, ndcY = (y + 0.5) / size.y * 2.0 - 1.0;
      const glm::dvec3 viewDir(ndcX / g.projection[0][0], ndcY / g.projection[1][1], -1.0);
      const glm::dvec3 d = glm::normalize(worldFromViewRotation * viewDir);
      Hit hit;
      for (const Plane& p : scene.planes) hitPlane(p, scene.eye, d, hit);
      for (const Box& b : scene.boxes) hitBox(b, scene.eye, d, hit);
      for (const Sphere& s : scene.spheres) hitSphere(s, scene.eye, d, hit);
      if (!std::isfinite(hit.t)) continue;
      const glm::dvec3 viewPoint = glm::dvec3(view * glm::dvec4(scene.eye + hit.t * d, 1.0));
      const auto i = static_cast<std::size_t>(y) * static_cast<std::size_t>(size.x) +
                     static_cast<std::size_t>(x);
      g.depth[i] = static_cast<float>(near / -viewPoint.z);
      const glm::vec3 viewNormal(glm::dmat3(view) * hit.normal);
      if (scene.roundNormalsToHalf) {
        g.encodedNormals[i] = reference::roundToHalf(reference::octahedralEncode(viewNormal));
        g.normals[i] = reference::octahedralDecode(g.encodedNormals[i]);
      } else {
        g.encodedNormals[i] = reference::octahedralEncode(viewNormal);
        g.normals[i] = viewNormal;
      }
    }
  return g;
}

}  // namespace fovea::test
