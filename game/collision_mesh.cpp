#include "game/collision_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::game {

glm::vec3 closestPointOnTriangle(const glm::vec3& p, const Triangle& t) {
  const glm::vec3 &a = t.v[0], &b = t.v[1], &c = t.v[2];
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + ab * (d1 / (d1 - d3));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0f)) return a;  // a degenerate (zero-area) triangle
  const float v = vb / sum, w = vc / sum;
  return a + ab * v + ac * w;
}

CollisionMesh::CollisionMesh(std::vector<Triangle> triangles, float cellM)
    : triangles_(std::move(triangles)), cell_(cellM) {
  if (triangles_.empty()) return;
  glm::vec2 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const Triangle& t : triangles_)
    for (const glm::vec3& v : t.v) {
      lo = glm::min(lo, glm::vec2(v.x, v.z));
      hi = glm::max(hi, glm::vec2(v.x, v.z));
    }
  origin_ = lo;
  cells_ = glm::max(glm::ivec2(glm::ceil((hi - lo) / cell_)), glm::ivec2(1));
  buckets_.resize(static_cast<std::size_t>(cells_.x) * static_cast<std::size_t>(cells_.y));
  stamp_.assign(triangles_.size(), 0);
  for (std::uint32_t i = 0; i < triangles_.size(); ++i) {
    const Triangle& t = triangles_[i];
    glm::vec2 tlo(t.v[0].x, t.v[0].z), thi = tlo;
    for (const glm::vec3& v : t.v) {
      tlo = glm::min(tlo, glm::vec2(v.x, v.z));
      thi = glm::max(thi, glm::vec2(v.x, v.z));
    }
    const glm::ivec2 a = glm::clamp(cellOf(tlo), glm::ivec2(0), cells_ - 1);
    const glm::ivec2 b = glm::clamp(cellOf(thi), glm::ivec2(0), cells_ - 1);
    for (int z = a.y; z <= b.y; ++z)
      for (int x = a.x; x <= b.x; ++x)
        buckets_[static_cast<std::size_t>(z * cells_.x + x)].push_back(i);
  }
}

glm::ivec2 CollisionMesh::cellOf(glm::vec2 xz) const {
  return glm::ivec2(glm::floor((xz - origin_) / cell_));
}

CollisionMesh CollisionMesh::fromWorld(ecs::World& world, const scene::SceneAssets& assets) {
  std::vector<Triangle> triangles;
  world.view<scene::MeshRenderer, scene::Transform>().each([&](const scene::MeshRenderer& renderer,
                                                               const scene::Transform& transform) {
    const scene::MeshData& mesh = assets.mesh(renderer.mesh);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
      Triangle t;
      for (int k = 0; k < 3; ++k)
        t.v[static_cast<std::size_t>(k)] = glm::vec3(
            transform.world *
            glm::vec4(mesh.vertices[mesh.indices[i + static_cast<std::size_t>(k)]].position, 1.0f));
      triangles.push_back(t);
    }
  });
  return CollisionMesh(std::move(triangles));
}

std::optional<float> CollisionMesh::groundBelow(glm::vec3 from) const {
  std::optional<float> best;
  const glm::vec2 p(from.x, from.z);
  forEachNear(p, p, [&](const Triangle& t) {
    // Barycentric test in XZ, then the plane's height there.
    const glm::vec2 a(t.v[0].x, t.v[0].z), b(t.v[1].x, t.v[1].z), c(t.v[2].x, t.v[2].z);
    const float area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-9f) return;  // a vertical face carries no one
    const float w1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / area;
    const float w2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / area;
    const float w0 = 1.0f - w1 - w2;
    if (w0 < -1e-5f || w1 < -1e-5f || w2 < -1e-5f) return;
    const float y = w0 * t.v[0].y + w1 * t.v[1].y + w2 * t.v[2].y;
    if (y <= from.y + 1e-4f && (!best || y > *best)) best = y;
  });
  return best;
}

}  // namespace fovea::game
