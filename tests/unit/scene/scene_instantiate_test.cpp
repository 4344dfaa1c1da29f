// A scene file that places tests/unit/scene/data/hierarchy.gltf, adds a light
// and two cameras; world positions worked out by hand.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/ecs/world.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/scene_instantiate.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

const ScenePlaceholders placeholders{"/nonexistent-build", FOVEA_SOURCE_DIR};

TEST(SceneInstantiate, PlacesTheGltfAndAddsLightsAndCameras) {
  auto description = parseSceneDescription(R"({
      "gltf": [{"file": "${source}/tests/unit/scene/data/hierarchy.gltf",
                "translation": [0, 0, 10]}],
      "lights": [{"name": "extra", "type": "directional", "direction": [1, 0, 0]}],
      "cameras": [{"name": "one", "position": [0, 0, 1]}, {"name": "two", "position": [0, 0, 2]}],
      "active_camera": "two"})",
                                           "test.json", placeholders);
  ASSERT_TRUE(description.has_value()) << description.error().message;
  ecs::World world;
  SceneAssets assets;
  auto scene = instantiateScene(*description, "test.json", world, assets);
  ASSERT_TRUE(scene.has_value()) << scene.error().message;
  updateWorldTransforms(world);
  EXPECT_EQ(scene->triangleCount, 1u);
  // 2 lights in the glTF + 1 extra.
  EXPECT_EQ(world.count<Light>(), 3u);
  // 1 camera in the glTF + 2 extra; "two" is active.
  EXPECT_EQ(world.count<Camera>(), 3u);
  ASSERT_TRUE(world.hasResource<ActiveCamera>());
  EXPECT_EQ(world.resource<ActiveCamera>().entity, scene->cameras[1]);
  // The lamp was at (1,1,6) inside the glTF; the entry moves it by (0,0,10).
  world.view<NodeName, Transform>().each([&](const NodeName& n, const Transform& t) {
    if (n.value == "lamp") {
      EXPECT_NEAR(t.world[3].x, 1.0f, 1e-5f);
      EXPECT_NEAR(t.world[3].y, 1.0f, 1e-5f);
      EXPECT_NEAR(t.world[3].z, 16.0f, 1e-5f);
    }
    if (n.value == "extra") {
      const glm::vec3 d = lightDirection(t.world);
      EXPECT_NEAR(d.x, 1.0f, 1e-5f);
    }
  });
}

TEST(SceneInstantiate, MissingGltfFailsWithItsHintAndAddsNothing) {
  auto description = parseSceneDescription(
      R"({"gltf": [{"file": "${build}/assets/dragon_box.glb", "missing_hint": "fetch it"}]})",
      "dragon.json", placeholders);
  ASSERT_TRUE(description.has_value());
  ecs::World world;
  SceneAssets assets;
  auto scene = instantiateScene(*description, "dragon.json", world, assets);
  ASSERT_FALSE(scene.has_value());
  EXPECT_THAT(scene.error().message, ::testing::HasSubstr("fetch it"));
  EXPECT_EQ(world.aliveCount(), 0u);
}

}  // namespace
}  // namespace fovea::scene
