// Loading a scene for a program (engine/scene/scene_file.hpp):
// tests/data/scenes/every_key.json uses each key and each placeholder that
// docs/scene-files.md documents; the loader sets every placeholder itself.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "engine/scene/camera.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/scene_file.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr float degToRad = std::numbers::pi_v<float> / 180.0f;

// The scene's ${build} entry names a file in the scene's own folder.
const fs::path dataDir = fs::path(FOVEA_SOURCE_DIR) / "tests/data/scenes";

void expectNear(const glm::vec3& a, const glm::vec3& b) {
  EXPECT_NEAR(a.x, b.x, 1e-4f) << "x";
  EXPECT_NEAR(a.y, b.y, 1e-4f) << "y";
  EXPECT_NEAR(a.z, b.z, 1e-4f) << "z";
}

// World bounds of the quads, by centre x (they sit at distinct x or y).
std::vector<Aabb> quadBounds(ecs::World& world) {
  std::vector<Aabb> bounds;
  world.view<MeshRenderer>().each([&](const MeshRenderer& r) { bounds.push_back(r.worldBounds); });
  std::sort(bounds.begin(), bounds.end(), [](const Aabb& a, const Aabb& b) {
    return a.center().x != b.center().x ? a.center().x < b.center().x : a.center().y < b.center().y;
  });
  return bounds;
}

TEST(SceneFile, SourcePlaceholderIsTheRepository) {
  EXPECT_EQ(fs::path(sourceDir()).lexically_normal(),
            fs::path(FOVEA_SOURCE_DIR).lexically_normal());
}

TEST(SceneFile, LoadsEveryDocumentedKeyAndPlaceholder) {
  LoadedScene scene;
  auto loaded = loadScene(dataDir / "every_key.json", dataDir, scene);
  ASSERT_TRUE(loaded.has_value()) << loaded.error().message;
  EXPECT_EQ(scene.name, "every key");
  EXPECT_FALSE(scene.bareGltf);

  // gltf: ${scene_dir}, ${source}, ${build} and a relative name, each with
  // its translation, rotation_deg and scale (one number or three).
  const std::vector<Aabb> quads = quadBounds(scene.world);
  ASSERT_EQ(quads.size(), 4u);
  expectNear(quads[0].center(), {-2, 0.5f, -1});  // ${build}: turned 90° about +Y
  expectNear(quads[0].size(), {0, 2, 2});
  expectNear(quads[1].center(), {0, 0, 0});  // ${scene_dir}: −90° about X, scale 4: a floor
  expectNear(quads[1].size(), {8, 0, 8});
  expectNear(quads[2].center(), {0, 1, -2});  // ${source}: scale [1, 0.5, 1]
  expectNear(quads[2].size(), {2, 1, 0});
  expectNear(quads[3].center(), {2, 0.5f, -1});  // relative to the scene file
  expectNear(quads[3].size(), {0, 1, 2});

  // lights, each key.
  std::map<std::string, std::pair<Light, glm::mat4>> lights;
  scene.world.view<NodeName, Light, Transform>().each(
      [&](const NodeName& n, const Light& l, const Transform& t) {
        lights[n.value] = {l, t.world};
      });
  ASSERT_EQ(lights.size(), 3u);
  const auto& [sun, sunWorld] = lights.at("sun");
  EXPECT_EQ(sun.type, LightType::directional);
  EXPECT_EQ(sun.color, glm::vec3(1, 0.9f, 0.8f));
  EXPECT_FLOAT_EQ(sun.intensity, 0.6f);
  expectNear(lightDirection(sunWorld), glm::normalize(glm::vec3(0.3f, -1, -0.2f)));
  const auto& [bulb, bulbWorld] = lights.at("bulb");
  EXPECT_EQ(bulb.type, LightType::point);
  EXPECT_FLOAT_EQ(bulb.rangeM, 8.0f);
  expectNear(glm::vec3(bulbWorld[3]), {0, 2, 0});
  const auto& [torch, torchWorld] = lights.at("torch");
  EXPECT_EQ(torch.type, LightType::spot);
  EXPECT_FLOAT_EQ(torch.innerConeRad, 15 * degToRad);
  EXPECT_FLOAT_EQ(torch.outerConeRad, 40 * degToRad);
  expectNear(lightDirection(torchWorld), glm::normalize(glm::vec3(0, -1, -1)));

  // cameras (look_at and orientation), active_camera.
  ASSERT_EQ(scene.cameras.size(), 2u);
  const Camera& front = scene.world.get<Camera>(scene.cameras[0]);
  EXPECT_FLOAT_EQ(front.verticalFovRad, 50 * degToRad);
  EXPECT_FLOAT_EQ(front.nearM, 0.1f);
  const glm::mat4 frontWorld = scene.world.get<Transform>(scene.cameras[0]).world;
  expectNear(-glm::vec3(frontWorld[2]), glm::normalize(glm::vec3(0, -1, -4)));
  const Camera& above = scene.world.get<Camera>(scene.cameras[1]);
  EXPECT_FLOAT_EQ(above.verticalFovRad, 60 * degToRad);  // the defaults
  EXPECT_FLOAT_EQ(above.nearM, 0.05f);
  expectNear(-glm::vec3(scene.world.get<Transform>(scene.cameras[1]).world[2]), {0, -1, 0});
  ASSERT_NE(scene.world.tryResource<ActiveCamera>(), nullptr);
  EXPECT_EQ(scene.world.resource<ActiveCamera>().entity, scene.cameras[0]);

  // camera_paths: the closed orbit loops, the dolly stops at its end.
  ASSERT_EQ(scene.paths.size(), 2u);
  EXPECT_EQ(scene.paths[0].name(), "orbit");
  expectNear(scene.paths[0].at(7.0).position, scene.paths[0].at(1.0).position);
  EXPECT_EQ(scene.paths[1].name(), "dolly");
  expectNear(scene.paths[1].at(10.0).position, {0, 1, 2});

  // display, default_gaze_px, features, ao.
  EXPECT_FLOAT_EQ(scene.display.widthCm, 60.0f);
  EXPECT_FLOAT_EQ(scene.display.heightCm, 34.0f);
  EXPECT_FLOAT_EQ(scene.display.distanceCm, 70.0f);
  EXPECT_EQ(scene.display.resolutionPx, glm::ivec2(1920, 1080));
  ASSERT_TRUE(scene.defaultGazePx.has_value());
  EXPECT_EQ(*scene.defaultGazePx, glm::vec2(960, 400));
  EXPECT_TRUE(scene.textured);
  EXPECT_TRUE(scene.specular);
  // ao: the estimator, radius and intensity reach the loaded scene.
  EXPECT_EQ(scene.ao.estimator, ao::AoEstimator::gtao);
  EXPECT_EQ(scene.ao.radiusM, 0.75f);
  EXPECT_EQ(scene.ao.intensity, 2.0f);
  // look: automatic exposure with its key, ambient and sky.
  EXPECT_FALSE(scene.look.exposure.has_value());
  EXPECT_EQ(scene.look.autoExposureKey, 0.2f);
  EXPECT_EQ(scene.look.ambient, glm::vec3(0.3f, 0.3f, 0.35f));
  EXPECT_EQ(scene.look.skyColor, glm::vec3(0.5f, 0.7f, 1.0f));
}

// `fovea render --scene every_key.json` run in the scene's folder: the file
// has no folder in its name, and ${scene_dir} is still set (it used to fail
// with "${scene_dir} is not set by the program loading the scene").
TEST(SceneFile, SceneDirIsSetForAFileNamedWithoutAFolder) {
  const fs::path before = fs::current_path();
  fs::current_path(dataDir);
  LoadedScene scene;
  auto loaded = loadScene("every_key.json", dataDir, scene);
  fs::current_path(before);
  ASSERT_TRUE(loaded.has_value()) << loaded.error().message;
  EXPECT_EQ(quadBounds(scene.world).size(), 4u);
}

TEST(SceneFile, BareGltfGetsItsStemAndEveryFeature) {
  LoadedScene scene;
  auto loaded = loadScene(dataDir / "quad.gltf", dataDir, scene);
  ASSERT_TRUE(loaded.has_value()) << loaded.error().message;
  EXPECT_TRUE(scene.bareGltf);
  EXPECT_EQ(scene.name, "quad");
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_TRUE(scene.paths.empty());
  EXPECT_TRUE(scene.textured);
  EXPECT_TRUE(scene.specular);
  ASSERT_EQ(quadBounds(scene.world).size(), 1u);
  expectNear(quadBounds(scene.world)[0].size(), {2, 2, 0});  // world bounds are updated
}

TEST(SceneFile, ErrorsNameTheFile) {
  LoadedScene missing;
  auto r = loadScene(dataDir / "nope.json", dataDir, missing);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message, AllOf(HasSubstr("nope.json"), HasSubstr("does not exist")));

  LoadedScene wrongKind;
  r = loadScene(dataDir / "open_box.json", dataDir / "no-build", wrongKind);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message, AllOf(HasSubstr("open_box.json: gltf[0].file"),
                                       HasSubstr("no-build/assets/box.glb does not exist")));

  LoadedScene notAScene;
  r = loadScene(fs::path(FOVEA_SOURCE_DIR) / "README.md", dataDir, notAScene);
  ASSERT_FALSE(r.has_value());
  EXPECT_THAT(r.error().message,
              AllOf(HasSubstr("README.md"), HasSubstr("expected a scene description (.json)"),
                    HasSubstr("\".md\"")));
}

}  // namespace
}  // namespace fovea::scene
