#pragma once
// MeshRenderer: what to draw for an entity, and its world-space bounding box
// (refreshed by updateWorldBounds after updateWorldTransforms) for culling.
#include "engine/scene/aabb.hpp"
#include "engine/scene/scene_handles.hpp"

namespace fovea::ecs {
class World;
}

namespace fovea::scene {

struct MeshRenderer {
  MeshHandle mesh;
  MaterialHandle material;
  Aabb localBounds;  // the mesh's bounds, copied so culling needs no asset lookup
  Aabb worldBounds;
};

void updateWorldBounds(ecs::World& world);

}  // namespace fovea::scene
