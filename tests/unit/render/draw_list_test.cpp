// collectGBufferDraws: which MeshRenderers the G-buffer pass draws, and with
// which variant, decided on the CPU (no GL).
#include <numbers>

#include <gtest/gtest.h>

#include "engine/ecs/world.hpp"
#include "engine/render/collect_draws.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::render {
namespace {

class GBufferDraws : public ::testing::Test {
 protected:
  void SetUp() override {
    scene::MeshData cube;
    cube.name = "cube";
    cube.bounds = {glm::vec3(-0.5f), glm::vec3(0.5f)};
    cube.hasUvs = true;
    meshWithUvs = assets.add(cube);
    cube.hasUvs = false;
    meshWithoutUvs = assets.add(cube);
    scene::Material material;
    material.name = "plain";
    plain = assets.add(material);
    scene::Material textured;
    textured.name = "textured";
    textured.diffuseTexture = assets.add(scene::TextureData{"checker", 1, 1, {255, 0, 0, 255}});
    texturedMaterial = assets.add(textured);
  }

  void addCube(glm::vec3 at, scene::MeshHandle mesh, scene::MaterialHandle material) {
    const ecs::Entity e = world.create();
    auto& transform = world.emplace<scene::Transform>(e);
    transform.translation = at;
    auto& renderer = world.emplace<scene::MeshRenderer>(e);
    renderer.mesh = mesh;
    renderer.material = material;
    renderer.localBounds = assets.mesh(mesh).bounds;
  }

  GBufferDrawList collect(bool useTextures = true) {
    scene::updateWorldTransforms(world);
    scene::updateWorldBounds(world);
    const glm::mat4 projection =
        scene::reversedZInfinitePerspective(std::numbers::pi_v<float> / 2.0f, 1.0f, 0.1f);
    return collectGBufferDraws(world, assets, projection, useTextures);  // camera at the origin
  }

  ecs::World world;
  scene::SceneAssets assets;
  scene::MeshHandle meshWithUvs, meshWithoutUvs;
  scene::MaterialHandle plain, texturedMaterial;
};

TEST_F(GBufferDraws, CullsByWorldBoundsNotMeshBounds) {
  addCube({0, 0, -5}, meshWithUvs, plain);
  addCube({0, 0, 5}, meshWithUvs, plain);    // behind
  addCube({20, 0, -5}, meshWithUvs, plain);  // far right
  const GBufferDrawList list = collect();
  ASSERT_EQ(list.draws.size(), 1u);
  EXPECT_EQ(list.culled, 2u);
  EXPECT_EQ(list.draws[0].world[3], glm::vec4(0, 0, -5, 1));
}

TEST_F(GBufferDraws, TexturedOnlyWithATextureAndUvsAndUntexturedFirst) {
  addCube({1, 0, -5}, meshWithUvs, texturedMaterial);
  addCube({-1, 0, -5}, meshWithoutUvs, texturedMaterial);  // no UVs: cannot sample
  addCube({0, 0, -6}, meshWithUvs, plain);
  const GBufferDrawList list = collect();
  ASSERT_EQ(list.draws.size(), 3u);
  EXPECT_FALSE(list.draws[0].textured);
  EXPECT_FALSE(list.draws[1].textured);
  EXPECT_TRUE(list.draws[2].textured);
  EXPECT_EQ(list.draws[2].mesh, meshWithUvs);

  const GBufferDrawList untextured = collect(false);
  for (const GBufferDraw& draw : untextured.draws) EXPECT_FALSE(draw.textured);
}

}  // namespace
}  // namespace fovea::render
