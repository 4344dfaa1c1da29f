// glTF import of the small files in data/ (see data/make_data.py for how
// they were made); every expected value is worked out by hand in the comment.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/core/file.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

using ::testing::HasSubstr;

const std::string dataDir = FOVEA_SOURCE_DIR "/tests/unit/scene/data/";

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

ecs::Entity findByName(ecs::World& world, const std::string& name) {
  ecs::Entity found = ecs::nullEntity;
  world.view<NodeName>().each([&](ecs::Entity e, const NodeName& n) {
    if (n.value == name) found = e;
  });
  return found;
}

struct Imported {
  ecs::World world;
  SceneAssets assets;
  GltfImportResult result;
};

// Imports a file that must load, and updates world matrices.
void importOk(const std::string& file, Imported& out) {
  auto result = importGltf(dataDir + file, out.world, out.assets);
  ASSERT_TRUE(result.has_value()) << result.error().message;
  out.result = *result;
  updateWorldTransforms(out.world);
  updateWorldBounds(out.world);
}

TEST(GltfImport, EmbeddedBufferTriangleWithComputedNormals) {
  Imported s;
  importOk("triangle_embedded.gltf", s);
  EXPECT_EQ(s.result.nodeCount, 1u);
  EXPECT_EQ(s.result.meshRendererCount, 1u);
  EXPECT_EQ(s.result.triangleCount, 1u);
  ASSERT_EQ(s.assets.meshes.size(), 1u);
  const MeshData& mesh = s.assets.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[1].position, glm::vec3(1, 0, 0));
  EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 1, 0));
  EXPECT_THAT(mesh.indices, ::testing::ElementsAre(0u, 1u, 2u));
  // No NORMAL: cross((1,0,0), (0,1,0)) = +Z at every vertex.
  for (const Vertex& v : mesh.vertices) expectNear(v.normal, {0, 0, 1});
  EXPECT_FALSE(mesh.hasUvs);
  // The node moves it to z = -2; bounds follow.
  const ecs::Entity e = findByName(s.world, "triangle");
  ASSERT_FALSE(e.isNull());
  expectNear(s.world.get<MeshRenderer>(e).worldBounds.min, {0, 0, -2});
  expectNear(s.world.get<MeshRenderer>(e).worldBounds.max, {1, 1, -2});
}

TEST(GltfImport, HierarchyWorldMatricesLightsAndCamera) {
  Imported s;
  importOk("hierarchy.gltf", s);
  EXPECT_EQ(s.result.nodeCount, 5u);
  EXPECT_EQ(s.result.lightCount, 2u);
  EXPECT_EQ(s.result.cameraCount, 1u);
  EXPECT_EQ(s.result.roots.size(), 3u);

  // root: T(1,0,0)·Rz(90°); child: T(1,0,0)·S(2) under it.
  const ecs::Entity child = findByName(s.world, "child");
  const glm::mat4& childWorld = s.world.get<Transform>(child).world;
  expectNear(glm::vec3(childWorld[3]), {1, 1, 0});
  // Mesh vertex (1,0,0) → scale (2,0,0) + (1,0,0) = (3,0,0) → Rz90 (0,3,0) + (1,0,0).
  expectNear(glm::vec3(childWorld * glm::vec4(1, 0, 0, 1)), {1, 3, 0});
  // lamp (0,0,3) under child: (1,0,6) → Rz90 (0,1,6) + (1,0,0) = (1,1,6).
  const ecs::Entity lamp = findByName(s.world, "lamp");
  expectNear(glm::vec3(s.world.get<Transform>(lamp).world[3]), {1, 1, 6});
  const Light& candle = s.world.get<Light>(lamp);
  EXPECT_EQ(candle.type, LightType::point);
  EXPECT_FLOAT_EQ(candle.rangeM, 5.0f);
  EXPECT_FLOAT_EQ(candle.intensity, 20.0f);
  expectNear(candle.color, {1, 0.8f, 0.5f});

  // sun: given as a matrix, Rx(-90°) and T(0,10,0): shines straight down.
  const ecs::Entity sun = findByName(s.world, "sun");
  EXPECT_EQ(s.world.get<Light>(sun).type, LightType::directional);
  const glm::mat4& sunWorld = s.world.get<Transform>(sun).world;
  expectNear(glm::vec3(sunWorld[3]), {0, 10, 0});
  expectNear(lightDirection(sunWorld), {0, -1, 0});

  const ecs::Entity eye = findByName(s.world, "eye");
  EXPECT_FLOAT_EQ(s.world.get<Camera>(eye).verticalFovRad, 0.8f);
  EXPECT_FLOAT_EQ(s.world.get<Camera>(eye).nearM, 0.1f);
}

TEST(GltfImport, InterleavedBufferWithStrideMaterialAndTexture) {
  Imported s;
  importOk("interleaved.gltf", s);
  // The POINTS primitive is skipped with a warning naming the mesh.
  EXPECT_EQ(s.result.meshRendererCount, 1u);
  ASSERT_EQ(s.result.warnings.size(), 1u);
  EXPECT_THAT(s.result.warnings[0], HasSubstr("mesh 0 (\"quad\") primitive 1"));
  EXPECT_THAT(s.result.warnings[0], HasSubstr("skipped"));

  ASSERT_EQ(s.assets.meshes.size(), 1u);
  const MeshData& mesh = s.assets.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 4u);
  // Stride 32: position at +0, normal at +12, uv at +24 of each vertex.
  EXPECT_EQ(mesh.vertices[2].position, glm::vec3(2, 3, 0));
  EXPECT_EQ(mesh.vertices[2].normal, glm::vec3(0, 1, 0));
  EXPECT_EQ(mesh.vertices[2].uv, glm::vec2(1, 1));
  EXPECT_EQ(mesh.vertices[3].position, glm::vec3(0, 3, 0));
  EXPECT_EQ(mesh.vertices[3].uv, glm::vec2(0, 1));
  EXPECT_THAT(mesh.indices, ::testing::ElementsAre(0u, 1u, 2u, 0u, 2u, 3u));
  EXPECT_TRUE(mesh.hasUvs);
  EXPECT_EQ(mesh.bounds.max, glm::vec3(2, 3, 0));

  // baseColor (1, .5, .25), metallic 0, roughness .5 → shininess 2/.0625 − 2 = 30.
  ASSERT_EQ(s.assets.materials.size(), 1u);
  const Material& material = s.assets.materials[0];
  EXPECT_EQ(material.name, "tiles");
  expectNear(material.diffuseColor, {1, 0.5f, 0.25f});
  EXPECT_FLOAT_EQ(material.shininess, 30.0f);
  ASSERT_TRUE(material.diffuseTexture.has_value());
  const TextureData& texture = s.assets.texture(*material.diffuseTexture);
  EXPECT_EQ(texture.width, 2);
  EXPECT_EQ(texture.height, 1);
  // The PNG holds a red pixel and a half-transparent green one.
  EXPECT_THAT(texture.rgba8, ::testing::ElementsAre(255, 0, 0, 255, 0, 255, 0, 128));
}

TEST(GltfImport, SparseAccessorsReplaceValues) {
  Imported s;
  importOk("sparse.gltf", s);
  ASSERT_EQ(s.assets.meshes.size(), 1u);
  const MeshData& mesh = s.assets.meshes[0];
  ASSERT_EQ(mesh.vertices.size(), 3u);
  // POSITION base (0,0,0) (1,0,0) (0,1,0); sparse sets vertex 1 to (4,0,0).
  EXPECT_EQ(mesh.vertices[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(mesh.vertices[1].position, glm::vec3(4, 0, 0));
  EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 1, 0));
  // TEXCOORD_0 without bufferView is zeros; sparse sets vertex 2 to (0.5, 0.25).
  EXPECT_EQ(mesh.vertices[0].uv, glm::vec2(0, 0));
  EXPECT_EQ(mesh.vertices[2].uv, glm::vec2(0.5f, 0.25f));
  // No indices: 0, 1, 2.
  EXPECT_THAT(mesh.indices, ::testing::ElementsAre(0u, 1u, 2u));
  for (const Vertex& v : mesh.vertices) expectNear(v.normal, {0, 0, 1});
}

TEST(GltfImport, BinaryGlb) {
  Imported s;
  importOk("triangle.glb", s);
  ASSERT_EQ(s.assets.meshes.size(), 1u);
  EXPECT_EQ(s.assets.meshes[0].vertices[1].position, glm::vec3(1, 0, 0));
  const ecs::Entity e = findByName(s.world, "triangle");
  expectNear(glm::vec3(s.world.get<Transform>(e).world[3]), {0, 0, -2});
}

TEST(GltfImport, ParentOptionHangsTheScenesRootsBelowAnEntity) {
  ecs::World world;
  SceneAssets assets;
  const ecs::Entity holder = world.create();
  world.emplace<Transform>(holder).translation = {0, 5, 0};
  GltfImportOptions options;
  options.parent = holder;
  auto result = importGltf(dataDir + "triangle_embedded.gltf", world, assets, options);
  ASSERT_TRUE(result.has_value()) << result.error().message;
  updateWorldTransforms(world);
  expectNear(glm::vec3(world.get<Transform>(result->roots[0]).world[3]), {0, 5, -2});
}

TEST(GltfImport, SharedMeshIsStoredOnce) {
  Imported s;
  importOk("hierarchy.gltf", s);
  EXPECT_EQ(s.assets.meshes.size(), 1u);
}

}  // namespace
}  // namespace fovea::scene

namespace fovea::scene {
namespace {

std::string bytesOf(const std::string& name) {
  auto bytes = core::readTextFile(dataDir + name);
  EXPECT_TRUE(bytes) << bytes.error().message;
  return bytes.value_or("");
}

TEST(GltfImportFromMemory, GlbBytesImportAsTheFileDoes) {
  ecs::World world;
  SceneAssets assets;
  auto result = importGltfFromMemory(bytesOf("triangle.glb"), "download.glb", world, assets);
  ASSERT_TRUE(result) << result.error().message;
  // triangle.glb: one node with one triangle (see BinaryGlb above).
  EXPECT_EQ(result->nodeCount, 1u);
  EXPECT_EQ(result->triangleCount, 1u);
  ASSERT_EQ(assets.meshes.size(), 1u);
  EXPECT_EQ(assets.meshes[0].vertices.size(), 3u);
}

TEST(GltfImportFromMemory, ExternalBufferFileIsNotRead) {
  // hierarchy.gltf's buffer is the file hierarchy.bin beside it.
  ecs::World world;
  SceneAssets assets;
  auto result = importGltfFromMemory(bytesOf("hierarchy.gltf"), "memory.gltf", world, assets);
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("memory.gltf: "));
  EXPECT_THAT(result.error().message, HasSubstr("\"hierarchy.bin\" is an external file"));
  EXPECT_TRUE(assets.meshes.empty());
}

}  // namespace
}  // namespace fovea::scene
