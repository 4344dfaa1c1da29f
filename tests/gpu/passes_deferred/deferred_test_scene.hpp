#pragma once
// Hand-made scenes for the deferred-pipeline gpu tests: meshes built here
// (a quad, a UV sphere), entities with known transforms, and the GPU-side
// caches a frame needs.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/ecs/world.hpp"
#include "engine/passes/gbuffer.hpp"
#include "engine/passes/lighting.hpp"
#include "engine/reference/lighting.hpp"
#include "engine/render/draw_list.hpp"
#include "engine/render/gpu_scene_cache.hpp"
#include "engine/scene/scene_assets.hpp"

namespace fovea::test {

// A square of side `size` in the mesh's XY plane, facing +Z, UVs 0…1.
scene::MeshData makeQuad(float size);
// A UV sphere of `radius` about the origin with outward normals.
scene::MeshData makeSphere(float radius, int rings, int segments);

struct TestScene {
  ecs::World world;
  scene::SceneAssets assets;
  render::GpuSceneCache gpu;
  glm::mat4 view{1.0f};  // camera at the origin looking down −Z unless a test moves it
  glm::mat4 projection{1.0f};

  scene::MaterialHandle addMaterial(glm::vec3 diffuse, glm::vec3 specular = glm::vec3(0.04f),
                                    float shininess = 32.0f);
  ecs::Entity add(scene::MeshHandle mesh, scene::MaterialHandle material, glm::vec3 translation,
                  glm::quat rotation = glm::quat(1, 0, 0, 0), glm::vec3 scale = glm::vec3(1.0f));
  // The lighting tests' stage: a 30 m floor tilted towards the camera 1 m
  // below it and a 1 m sphere 5 m ahead, with specular materials.
  void addFloorAndSphere();
  // Runs the transform and bounds systems; call after the last add.
  void update();
  // Collects and uploads the draws (a failure fails the test) for the pass;
  // the inputs point into `draws`, valid until the next call.
  passes::GBufferInputs gbufferInputs(bool useTextures = true);
  render::DrawList draws;
};

// The CPU reference's parameters for the lighting pass with these settings,
// lights and projection (the model is the same; only the types differ).
reference::ReferenceLightingParams referenceLightingParams(const passes::LightingSettings& settings,
                                                           const render::SceneLights& lights,
                                                           const glm::mat4& projection);

// Angle between two directions in degrees, by atan2 (exact near 0).
double angleDeg(const glm::dvec3& a, const glm::dvec3& b);

// Row-major (bottom row first, as GL stores) pixel centre → view-space ray
// direction for a symmetric perspective (z = −1).
glm::dvec3 viewRay(int x, int y, int width, int height, double verticalFovRad);

}  // namespace fovea::test
