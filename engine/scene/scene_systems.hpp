#pragma once
// Registers the scene's per-frame systems at the start of Phase::render, so
// they run after animation has moved things and before anything draws:
// "world transforms" (updateWorldTransforms) then "world bounds".
// Call it before adding render systems.
namespace fovea::ecs {
class World;
}

namespace fovea::scene {

void addSceneSystems(ecs::World& world);

}  // namespace fovea::scene
