#include "engine/scene/transform.hpp"

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/gtx/matrix_decompose.hpp>

#include "engine/core/log.hpp"
#include "engine/ecs/world.hpp"

namespace fovea::scene {

glm::mat4 Transform::localMatrix() const {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

bool decomposeTrs(const glm::mat4& matrix, Transform& out) {
  glm::vec3 skew;
  glm::vec4 perspective;
  glm::vec3 scale;
  glm::quat rotation;
  glm::vec3 translation;
  if (!glm::decompose(matrix, scale, rotation, translation, skew, perspective)) return false;
  out.translation = translation;
  out.rotation = glm::normalize(rotation);
  out.scale = scale;
  return true;
}

namespace {

struct Ordered {
  ecs::Entity entity;
  int depth;
};

// Depth of `e` in the hierarchy, memoised per slot (-2: not yet known); -1
// while being computed, which is how a cycle shows up.
int depthOf(ecs::World& world, ecs::Entity e, std::vector<int>& memo, bool& cycle) {
  constexpr int inProgress = -1;
  if (memo[e.index] >= 0) return memo[e.index];
  if (memo[e.index] == inProgress) {
    cycle = true;
    return 0;
  }
  memo[e.index] = inProgress;
  const Transform& t = world.get<Transform>(e);
  int depth = 0;
  if (!t.parent.isNull() && world.has<Transform>(t.parent)) {
    depth = depthOf(world, t.parent, memo, cycle) + 1;
  }
  memo[e.index] = depth;
  return depth;
}

}  // namespace

void updateWorldTransforms(ecs::World& world) {
  std::vector<Ordered> order;
  std::vector<int> memo;
  order.reserve(world.count<Transform>());
  world.view<Transform>().each([&](ecs::Entity e, Transform&) {
    if (e.index >= memo.size()) memo.resize(std::size_t{e.index} + 1, -2);
    order.push_back({e, 0});
  });
  bool cycle = false;
  for (Ordered& o : order) o.depth = depthOf(world, o.entity, memo, cycle);
  if (cycle) core::logWarning("updateWorldTransforms: a Transform parent chain loops; cut there");
  std::stable_sort(order.begin(), order.end(),
                   [](const Ordered& a, const Ordered& b) { return a.depth < b.depth; });
  for (const Ordered& o : order) {
    Transform& t = world.get<Transform>(o.entity);
    const Transform* parent = t.parent.isNull() ? nullptr : world.tryGet<Transform>(t.parent);
    // In a cycle the parent may be at the same depth; treat the cut link as a root.
    const bool parentFirst = parent != nullptr && memo[t.parent.index] < o.depth;
    t.world = parentFirst ? parent->world * t.localMatrix() : t.localMatrix();
  }
}

}  // namespace fovea::scene
