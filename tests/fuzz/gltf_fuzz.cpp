// glTF / GLB bytes through fovea's container checks, tinygltf (Debian's
// prebuilt library, so outside the coverage) and the importer's validation
// into a World; then the world transforms and bounds a program computes next.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/core/log.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/gltf_import.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using namespace fovea;

namespace {

// What the importer promises of every mesh it accepts.
void checkMesh(const scene::MeshData& mesh) {
  FUZZ_CHECK(!mesh.vertices.empty());
  FUZZ_CHECK(mesh.indices.size() % 3 == 0);
  for (std::uint32_t index : mesh.indices) FUZZ_CHECK(index < mesh.vertices.size());
  for (const scene::Vertex& v : mesh.vertices) {
    for (int c = 0; c < 3; ++c) {
      FUZZ_CHECK(std::isfinite(v.position[c]));
      FUZZ_CHECK(std::isfinite(v.normal[c]));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The importer logs each warning (skipped primitives, ...); at a thousand
  // inputs a second that output would be most of the work.
  static const bool quiet = (core::setLogLevel(core::LogLevel::error), true);
  static_cast<void>(quiet);
  ecs::World world;
  scene::SceneAssets assets;
  // ".gltf" in the name: the bytes alone ("glTF" magic or not) say .glb.
  auto imported =
      scene::importGltfFromMemory(fuzz::asText(data, size), "input.gltf", world, assets);
  if (!imported) {
    FUZZ_CHECK(!imported.error().message.empty());
    FUZZ_CHECK(assets.meshes.empty() && assets.materials.empty() && assets.textures.empty());
    return 0;
  }
  for (const scene::MeshData& mesh : assets.meshes) checkMesh(mesh);
  for (const scene::TextureData& texture : assets.textures) {
    FUZZ_CHECK(texture.width > 0 && texture.height > 0);
    FUZZ_CHECK(texture.rgba8.size() == static_cast<std::size_t>(texture.width) *
                                           static_cast<std::size_t>(texture.height) * 4);
  }
  std::size_t named = 0;
  world.view<scene::NodeName>().each([&](ecs::Entity, const scene::NodeName&) { ++named; });
  FUZZ_CHECK(named >= imported->nodeCount);
  std::size_t renderers = 0;
  world.view<scene::MeshRenderer>().each([&](ecs::Entity, const scene::MeshRenderer& renderer) {
    FUZZ_CHECK(renderer.mesh.index < assets.meshes.size());
    FUZZ_CHECK(renderer.material.index < assets.materials.size());
    ++renderers;
  });
  FUZZ_CHECK(renderers == imported->meshRendererCount);
  scene::updateWorldTransforms(world);
  scene::updateWorldBounds(world);
  return 0;
}
