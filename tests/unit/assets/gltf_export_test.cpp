// The binary glTF writer: byte layout, round trip through tinygltf's loader,
// determinism, and errors for scenes it must refuse.
#include "engine/scene/gltf_export.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "glb_reading.hpp"

namespace fovea::scene {
namespace {

using ::testing::HasSubstr;

// One unit right triangle in the z = 0 plane facing +z, and one candle light.
ExportScene triangleScene() {
  ExportScene scene;
  ExportMaterial stoneMaterial;
  stoneMaterial.name = "stone";
  stoneMaterial.baseColor = {0.5f, 0.4f, 0.3f, 1.0f};
  scene.materials.push_back(stoneMaterial);
  ExportNode node;
  node.name = "tri";
  node.material = 0;
  node.mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  node.mesh.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
  node.mesh.indices = {0, 1, 2};
  node.transform.translation = {0.0f, 2.0f, 0.0f};
  scene.nodes.push_back(node);
  ExportPointLight light;
  light.name = "light_candle";
  light.position = {1.0f, 2.0f, 3.0f};
  light.intensityCd = 3.0f;
  light.rangeM = 8.0f;
  scene.lights.push_back(light);
  return scene;
}

std::uint32_t readU32(const std::string& bytes, std::size_t offset) {
  std::uint32_t value = 0;
  std::memcpy(&value, bytes.data() + offset, 4);
  return value;
}

TEST(GltfExport, GlbHeaderAndChunksFollowTheSpecification) {
  auto bytes = encodeGlb(triangleScene());
  ASSERT_TRUE(bytes) << bytes.error().message;
  ASSERT_GE(bytes->size(), 28u);
  EXPECT_EQ(bytes->substr(0, 4), "glTF");
  EXPECT_EQ(readU32(*bytes, 4), 2u);             // container version
  EXPECT_EQ(readU32(*bytes, 8), bytes->size());  // total length
  EXPECT_EQ(readU32(*bytes, 16), 0x4E4F534Au);   // "JSON"
  const std::uint32_t jsonLength = readU32(*bytes, 12);
  EXPECT_EQ(jsonLength % 4, 0u);
  // BIN chunk: 3 positions + 3 normals (36 bytes each) + 3 indices (12 bytes).
  EXPECT_EQ(readU32(*bytes, 20 + jsonLength), 84u);
  EXPECT_EQ(readU32(*bytes, 24 + jsonLength), 0x004E4942u);  // "BIN\0"
}

TEST(GltfExport, RoundTripKeepsGeometryMaterialsAndLights) {
  auto bytes = encodeGlb(triangleScene());
  ASSERT_TRUE(bytes) << bytes.error().message;
  const auto glb = testing::readGlbBytes(*bytes);
  ASSERT_TRUE(glb.ok) << glb.error;
  ASSERT_EQ(glb.nodes.size(), 1u);
  EXPECT_EQ(glb.nodes[0].name, "tri");
  EXPECT_EQ(glb.nodes[0].material, 0);
  EXPECT_EQ(glb.materialCount, 1u);
  ASSERT_EQ(glb.nodes[0].positions.size(), 3u);
  EXPECT_EQ(glb.nodes[0].positions[1], glm::vec3(1, 0, 0));
  EXPECT_EQ(glb.nodes[0].normals[2], glm::vec3(0, 0, 1));
  EXPECT_EQ(glb.nodes[0].indices, (std::vector<std::uint32_t>{0, 1, 2}));
  ASSERT_EQ(glb.lights.size(), 1u);
  EXPECT_EQ(glb.lights[0].name, "light_candle");
  EXPECT_EQ(glb.lights[0].type, "point");
  EXPECT_DOUBLE_EQ(glb.lights[0].intensity, 3.0);
  EXPECT_EQ(glb.lights[0].position, glm::vec3(1, 2, 3));
}

TEST(GltfExport, SameSceneGivesSameBytes) {
  auto first = encodeGlb(triangleScene());
  auto second = encodeGlb(triangleScene());
  ASSERT_TRUE(first && second);
  EXPECT_EQ(*first, *second);
  auto moved = triangleScene();
  moved.lights[0].position.x = 1.5f;
  EXPECT_NE(*encodeGlb(moved), *first);
}

TEST(GltfExport, WritesAtomicallyToTheGivenPath) {
  const auto path = std::filesystem::temp_directory_path() / "fovea_gltf_export_test.glb";
  ASSERT_TRUE(writeGlb(path, triangleScene()));
  EXPECT_TRUE(testing::readGlb(path.string()).ok);
  EXPECT_FALSE(std::filesystem::exists(path.string() + ".tmp-" + std::to_string(::getpid())));
  std::filesystem::remove(path);
}

TEST(GltfExport, IndexPastTheVerticesIsAnErrorNamingNodeAndIndex) {
  auto scene = triangleScene();
  scene.nodes[0].mesh.indices[2] = 7;
  auto result = encodeGlb(scene);
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("node 'tri'"));
  EXPECT_THAT(result.error().message, HasSubstr("index 2 is 7"));
  EXPECT_THAT(result.error().message, HasSubstr("3 vertices"));
}

TEST(GltfExport, NonFinitePositionIsAnError) {
  auto scene = triangleScene();
  scene.nodes[0].mesh.positions[1].y = std::numeric_limits<float>::quiet_NaN();
  auto result = encodeGlb(scene);
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("position 1 is not finite"));
}

TEST(GltfExport, MismatchedNormalsMaterialsAndNamesAreErrors) {
  auto normals = triangleScene();
  normals.nodes[0].mesh.normals.pop_back();
  EXPECT_THAT(encodeGlb(normals).error().message, HasSubstr("2 normals for 3 positions"));

  auto notUnit = triangleScene();
  notUnit.nodes[0].mesh.normals[0] = {0, 0, 2};
  EXPECT_THAT(encodeGlb(notUnit).error().message, HasSubstr("normal 0 has length 2"));

  auto material = triangleScene();
  material.nodes[0].material = 4;
  EXPECT_THAT(encodeGlb(material).error().message, HasSubstr("material 4, the scene has 1"));

  auto names = triangleScene();
  names.lights[0].name = "tri";
  EXPECT_THAT(encodeGlb(names).error().message, HasSubstr("name 'tri' is already used"));

  auto partial = triangleScene();
  partial.nodes[0].mesh.indices.push_back(0);
  EXPECT_THAT(encodeGlb(partial).error().message, HasSubstr("multiple of 3"));
}

}  // namespace
}  // namespace fovea::scene
