// Scene description files: keys, defaults, placeholders, and the errors for
// unknown keys and wrong types (each naming the file and the key).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/scene/scene_description.hpp"

namespace fovea::scene {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const ScenePlaceholders placeholders{"/tmp/fovea-build", "/src/fovea"};
const std::filesystem::path file = "/scenes/test.json";

core::Result<SceneDescription> parse(std::string_view json) {
  return parseSceneDescription(json, file, placeholders);
}

std::string errorOf(std::string_view json) {
  auto r = parse(json);
  EXPECT_FALSE(r.has_value()) << json;
  return r ? std::string() : r.error().message;
}

TEST(SceneDescription, FullExample) {
  auto r = parse(R"({
    "name": "box",
    "gltf": [{"file": "${build}/assets/box.glb", "translation": [1, 2, 3],
              "rotation_deg": [0, 90, 0], "scale": 2, "missing_hint": "run x"}],
    "lights": [{"type": "spot", "position": [0, 3, 0], "direction": [0, -2, 0],
                "range_m": 10, "inner_cone_deg": 10, "outer_cone_deg": 30}],
    "cameras": [{"name": "a", "position": [0, 0, 5], "look_at": [0, 0, 0],
                 "vertical_fov_deg": 90, "near_m": 0.1}],
    "active_camera": "a",
    "camera_paths": [{"name": "p", "keyframes": [
        {"time_sec": 0, "position": [0, 0, 0]},
        {"time_sec": 2.5, "position": [1, 0, 0], "orientation": [0, 0.7071068, 0, 0.7071068]}]}],
    "display": {"width_cm": 60, "height_cm": 34, "distance_cm": 70, "resolution_px": [1920, 1080]},
    "default_gaze_px": [100, 200],
    "features": ["textured"]
  })");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->name, "box");
  ASSERT_EQ(r->gltf.size(), 1u);
  EXPECT_EQ(r->gltf[0].file, std::filesystem::path("/tmp/fovea-build/assets/box.glb"));
  EXPECT_EQ(r->gltf[0].fileAsWritten, "${build}/assets/box.glb");
  EXPECT_EQ(r->gltf[0].translation, glm::vec3(1, 2, 3));
  EXPECT_EQ(r->gltf[0].scale, glm::vec3(2));
  // 90° about +Y maps +X to −Z.
  const glm::vec3 x = r->gltf[0].rotation * glm::vec3(1, 0, 0);
  EXPECT_NEAR(x.z, -1.0f, 1e-6f);
  EXPECT_EQ(r->gltf[0].missingHint, "run x");

  ASSERT_EQ(r->lights.size(), 1u);
  EXPECT_EQ(r->lights[0].light.type, LightType::spot);
  EXPECT_EQ(r->lights[0].direction, glm::vec3(0, -1, 0));
  EXPECT_FLOAT_EQ(r->lights[0].light.outerConeRad, std::numbers::pi_v<float> / 6);

  ASSERT_EQ(r->cameras.size(), 1u);
  EXPECT_FLOAT_EQ(r->cameras[0].verticalFovRad, std::numbers::pi_v<float> / 2);
  // Looking from +Z at the origin: the camera's −Z is world −Z.
  const glm::vec3 forward = r->cameras[0].orientation * glm::vec3(0, 0, -1);
  EXPECT_NEAR(forward.z, -1.0f, 1e-6f);
  EXPECT_EQ(r->activeCamera, "a");

  ASSERT_EQ(r->cameraPaths.size(), 1u);
  ASSERT_EQ(r->cameraPaths[0].keyframes.size(), 2u);
  EXPECT_DOUBLE_EQ(r->cameraPaths[0].keyframes[1].timeSec, 2.5);
  // Quaternion (x,y,z,w) = (0, sin 45°, 0, cos 45°): 90° about +Y.
  const glm::vec3 turned = r->cameraPaths[0].keyframes[1].orientation * glm::vec3(1, 0, 0);
  EXPECT_NEAR(turned.z, -1.0f, 1e-5f);

  EXPECT_FLOAT_EQ(r->display.widthCm, 60);
  EXPECT_EQ(r->display.resolutionPx, glm::ivec2(1920, 1080));
  EXPECT_EQ(r->defaultGazePx, glm::vec2(100, 200));
  EXPECT_TRUE(r->features.textured);
  EXPECT_FALSE(r->features.specular);
}

TEST(SceneDescription, DefaultsAreThePapersDisplayAndNoFeatures) {
  auto r = parse("{}");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->name, "test");  // from the file name
  EXPECT_FLOAT_EQ(r->display.widthCm, 51.0f);
  EXPECT_FLOAT_EQ(r->display.heightCm, 28.5f);
  EXPECT_FLOAT_EQ(r->display.distanceCm, 65.0f);
  EXPECT_EQ(r->display.resolutionPx, glm::ivec2(1280, 720));
  EXPECT_FALSE(r->defaultGazePx.has_value());
  EXPECT_FALSE(r->features.textured);
}

TEST(SceneDescription, RelativeFilesAreRelativeToTheSceneFile) {
  auto r = parse(R"({"gltf": [{"file": "../models/a.glb"}, {"file": "${source}/b.gltf"}]})");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->gltf[0].file, std::filesystem::path("/models/a.glb"));
  EXPECT_EQ(r->gltf[1].file, std::filesystem::path("/src/fovea/b.gltf"));
}

TEST(SceneDescription, UnknownKeysNameTheKeyAndTheFile) {
  EXPECT_THAT(errorOf(R"({"lihgts": []})"),
              AllOf(HasSubstr("/scenes/test.json"), HasSubstr("unknown key \"lihgts\"")));
  EXPECT_THAT(errorOf(R"({"cameras": [{}, {"fov": 60}]})"),
              AllOf(HasSubstr("cameras[1]"), HasSubstr("unknown key \"fov\""),
                    HasSubstr("vertical_fov_deg")));
  EXPECT_THAT(errorOf(R"({"display": {"width": 50}})"),
              AllOf(HasSubstr("display"), HasSubstr("unknown key \"width\"")));
}

TEST(SceneDescription, WrongTypesSayWhatWasFound) {
  EXPECT_THAT(errorOf(R"({"lights": [{"type": "point", "color": "white"}]})"),
              AllOf(HasSubstr("/scenes/test.json: lights[0].color"),
                    HasSubstr("expected an array of 3 numbers, found string")));
  EXPECT_THAT(errorOf(R"({"lights": [{"type": "point", "position": [1, 2]}]})"),
              HasSubstr("found an array of 2"));
  EXPECT_THAT(
      errorOf(R"({"display": {"distance_cm": "far"}})"),
      AllOf(HasSubstr("display.distance_cm"), HasSubstr("expected a number, found string")));
  EXPECT_THAT(errorOf(R"({"gltf": {"file": "a.glb"}})"),
              AllOf(HasSubstr("gltf"), HasSubstr("expected an array of objects, found object")));
  EXPECT_THAT(errorOf(R"({"features": ["textured", 3]})"),
              AllOf(HasSubstr("features[1]"), HasSubstr("found number")));
  EXPECT_THAT(errorOf("[]"), HasSubstr("top level: expected an object, found array"));
}

TEST(SceneDescription, BadValuesAreErrors) {
  EXPECT_THAT(errorOf(R"({"features": ["shiny"]})"), HasSubstr("unknown feature \"shiny\""));
  EXPECT_THAT(errorOf(R"({"lights": [{"type": "area"}]})"), HasSubstr("found \"area\""));
  EXPECT_THAT(errorOf(R"({"lights": [{}]})"), HasSubstr("missing key \"type\""));
  EXPECT_THAT(errorOf(R"({"gltf": [{"file": "${home}/a.glb"}]})"),
              AllOf(HasSubstr("gltf[0].file"), HasSubstr("unknown placeholder ${home}")));
  EXPECT_THAT(errorOf(R"({"cameras": [{"name": "a"}], "active_camera": "b"})"),
              HasSubstr("no camera is named \"b\""));
  EXPECT_THAT(errorOf(R"({"camera_paths": [{"keyframes": [
                  {"time_sec": 1, "position": [0,0,0]}, {"time_sec": 1, "position": [0,0,1]}]}]})"),
              AllOf(HasSubstr("camera_paths[0].keyframes[1].time_sec"), HasSubstr("after")));
  EXPECT_THAT(errorOf(R"({"default_gaze_px": [1280, 10]})"), HasSubstr("outside the 1280 x 720"));
  EXPECT_THAT(errorOf(R"({"display": {"resolution_px": [1280.5, 720]}})"),
              HasSubstr("whole numbers"));
  EXPECT_THAT(errorOf(R"({"name": "x",)"),
              AllOf(HasSubstr("test.json"), HasSubstr("not valid JSON")));
}

TEST(SceneDescription, AoChoosesEstimatorRadiusAndIntensity) {
  auto r = parse(R"({"ao": {"estimator": "gtao", "radius_m": 0.75, "intensity": 2}})");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  EXPECT_EQ(r->ao.estimator, ao::AoEstimator::gtao);
  EXPECT_EQ(r->ao.radiusM, 0.75f);
  EXPECT_EQ(r->ao.intensity, 2.0f);
  auto some = parse(R"({"ao": {"estimator": "hemisphere", "intensity": 0}})");
  ASSERT_TRUE(some.has_value()) << some.error().message;
  EXPECT_EQ(some->ao.estimator, ao::AoEstimator::hemisphere);
  EXPECT_FALSE(some->ao.radiusM.has_value());  // the program's default stands
  EXPECT_EQ(some->ao.intensity, 0.0f);         // 0: no AO, allowed
  // Without "ao" nothing is chosen.
  auto none = parse("{}");
  ASSERT_TRUE(none.has_value()) << none.error().message;
  EXPECT_FALSE(none->ao.estimator || none->ao.radiusM || none->ao.intensity);
}

TEST(SceneDescription, LookSetsExposureAmbientAndSky) {
  auto fixed = parse(R"({"look": {"exposure": 1.5, "ambient": 0.4, "sky_color": [1, 2, 3]}})");
  ASSERT_TRUE(fixed.has_value()) << fixed.error().message;
  EXPECT_EQ(fixed->look.exposure, 1.5f);
  EXPECT_EQ(fixed->look.ambient, glm::vec3(0.4f));  // one number: grey
  EXPECT_EQ(fixed->look.skyColor, glm::vec3(1, 2, 3));
  EXPECT_FALSE(fixed->look.autoExposureKey.has_value());
  auto automatic = parse(R"({"look": {"exposure": "auto", "auto_exposure_key": 0.25}})");
  ASSERT_TRUE(automatic.has_value()) << automatic.error().message;
  EXPECT_FALSE(automatic->look.exposure.has_value());  // automatic
  EXPECT_EQ(automatic->look.autoExposureKey, 0.25f);
  auto none = parse("{}");
  ASSERT_TRUE(none.has_value()) << none.error().message;
  EXPECT_FALSE(none->look.exposure || none->look.autoExposureKey || none->look.ambient ||
               none->look.skyColor);
}

TEST(SceneDescription, BadLookValuesNameTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(errorOf(R"({"look": {"exposure": "bright"}})"),
            "/scenes/test.json: look.exposure: expected a positive finite number or \"auto\"");
  EXPECT_THAT(errorOf(R"({"look": {"exposure": 0}})"),
              AllOf(HasSubstr("look.exposure"), HasSubstr("found 0")));
  EXPECT_THAT(errorOf(R"({"look": {"exposure": 1e7}})"), HasSubstr("(0, 1e6]"));
  EXPECT_THAT(errorOf(R"({"look": {"auto_exposure_key": 1.5}})"),
              AllOf(HasSubstr("look.auto_exposure_key"), HasSubstr("(0, 1]")));
  EXPECT_EQ(errorOf(R"({"look": {"ambient": [-1, 0, 0]}})"),
            "/scenes/test.json: look.ambient: expected a radiance: each of r, g, b finite and >= "
            "0, found [-1, 0, 0]");
  EXPECT_THAT(errorOf(R"({"look": {"sky_color": "blue"}})"),
              AllOf(HasSubstr("look.sky_color"), HasSubstr("a number or [r, g, b]")));
  EXPECT_THAT(errorOf(R"({"look": {"sky_colour": [1, 1, 1]}})"),
              AllOf(HasSubstr("unknown key"), HasSubstr("sky_colour")));
  // 1e38 per channel is a float, their sum is not: caught as not finite.
  EXPECT_THAT(errorOf(R"({"look": {"ambient": [3e38, 3e38, 3e38]}})"), HasSubstr("look.ambient"));
}

TEST(SceneDescription, BadAoValuesNameTheFileTheKeyAndWhatIsAllowed) {
  EXPECT_EQ(errorOf(R"({"ao": {"estimator": "hbao"}})"),
            "/scenes/test.json: ao.estimator: expected hemisphere or gtao, found \"hbao\"");
  EXPECT_THAT(errorOf(R"({"ao": {"estimator": 1}})"),
              AllOf(HasSubstr("ao.estimator"), HasSubstr("expected a string")));
  EXPECT_EQ(errorOf(R"({"ao": {"radius_m": -0.5}})"),
            "/scenes/test.json: ao.radius_m: expected a positive finite radius in metres, found "
            "-0.5");
  EXPECT_THAT(errorOf(R"({"ao": {"radius_m": 0}})"),
              AllOf(HasSubstr("ao.radius_m"), HasSubstr("found 0")));
  // JSON has neither NaN nor infinity, and a number beyond a double is an
  // error of the file, not an exception (ao_choice_test checks NaN and
  // infinity themselves).
  EXPECT_THAT(errorOf(R"({"ao": {"radius_m": NaN}})"),
              AllOf(HasSubstr("/scenes/test.json"), HasSubstr("not valid JSON")));
  EXPECT_THAT(errorOf(R"({"ao": {"radius_m": 1e999}})"),
              AllOf(HasSubstr("/scenes/test.json"), HasSubstr("not valid JSON"),
                    HasSubstr("number overflow")));
  EXPECT_EQ(errorOf(R"({"ao": {"intensity": -1}})"),
            "/scenes/test.json: ao.intensity: expected a finite exponent >= 0 (1: the AO as "
            "estimated, 0: no AO), found -1");
  EXPECT_THAT(errorOf(R"({"ao": {"intensity": -1e-9}})"),
              AllOf(HasSubstr("ao.intensity"), HasSubstr("finite exponent")));
  EXPECT_THAT(errorOf(R"({"ao": {"radius": 1}})"),
              AllOf(HasSubstr("ao"), HasSubstr("unknown key \"radius\""), HasSubstr("radius_m")));
  EXPECT_THAT(errorOf(R"({"ao": "gtao"})"),
              AllOf(HasSubstr("ao"), HasSubstr("expected an object")));
}

TEST(SceneDescription, MissingGltfFileIsReportedWithItsHint) {
  auto r = parse(R"({"name": "dragon box", "gltf": [{"file": "${build}/nope.glb",
                     "missing_hint": "run tools/setup.sh"}]})");
  ASSERT_TRUE(r.has_value()) << r.error().message;
  auto check = checkSceneFilesExist(*r, file);
  ASSERT_FALSE(check.has_value());
  EXPECT_THAT(check.error().message,
              AllOf(HasSubstr("/tmp/fovea-build/nope.glb does not exist"),
                    HasSubstr("\"dragon box\" is unavailable"), HasSubstr("run tools/setup.sh")));
}

// The committed scene files parse (the .glb they name is built elsewhere).
TEST(SceneDescription, CommittedScenesParse) {
  // The cathedral is one generated file; the dragon box is the box plus the
  // baked dragon, scaled and set on the floor.
  for (const auto& [name, files] : {std::pair{"cathedral.json", 1u}, {"dragon_box.json", 2u}}) {
    auto r = loadSceneDescription(std::filesystem::path(FOVEA_SOURCE_DIR) / "assets/scenes" / name,
                                  placeholders.buildDir);
    ASSERT_TRUE(r.has_value()) << r.error().message;
    EXPECT_EQ(r->gltf.size(), files) << name;
    EXPECT_FALSE(r->cameras.empty()) << name;
    for (const auto& gltf : r->gltf) EXPECT_FALSE(gltf.missingHint.empty()) << name;
  }
}

}  // namespace
}  // namespace fovea::scene
