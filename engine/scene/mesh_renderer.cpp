#include "engine/scene/mesh_renderer.hpp"

#include "engine/ecs/world.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {

void updateWorldBounds(ecs::World& world) {
  world.view<Transform, MeshRenderer>().each([](const Transform& t, MeshRenderer& r) {
    r.worldBounds = r.localBounds.transformed(t.world);
  });
}

}  // namespace fovea::scene
