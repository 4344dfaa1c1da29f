#include "engine/scene/scene_systems.hpp"

#include "engine/ecs/world.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {

void addSceneSystems(ecs::World& world) {
  world.addSystem(ecs::Phase::render, "world transforms",
                  [](ecs::World& w, double) { updateWorldTransforms(w); });
  world.addSystem(ecs::Phase::render, "world bounds",
                  [](ecs::World& w, double) { updateWorldBounds(w); });
}

}  // namespace fovea::scene
