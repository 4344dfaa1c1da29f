#pragma once
// Where the window's player starts: the lens (field of view, near plane) of
// the scene's active camera (else its first camera, else one at the origin),
// a walker settled on the floor there, and the camera director. --camera
// picks a camera path (played from its beginning, nothing to blend from) or
// another camera to start walking from (the lens stays the active camera's).
#include <optional>
#include <string>

#include "engine/core/result.hpp"
#include "game/camera_director.hpp"
#include "game/collision_mesh.hpp"
#include "game/walk_scene.hpp"
#include "game/walker.hpp"

namespace fovea::game {

struct Player {
  NamedCamera lens;
  CollisionMesh collision;
  Walker walker;
  CameraDirector director;
};

// Errors when the walker cannot be settled or --camera names nothing in the scene.
core::Result<Player> startPlayer(scene::LoadedScene& scene,
                                 const std::optional<std::string>& camera);

}  // namespace fovea::game
