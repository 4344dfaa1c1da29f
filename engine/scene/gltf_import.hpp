#pragma once
// glTF 2.0 import (.gltf with external or data-URI buffers, and .glb) into a
// World: one entity per node (Transform, NodeName; MeshRenderer, Camera,
// Light where the node has them), meshes, materials and textures into
// SceneAssets. Everything read is validated first; on error nothing has been
// added to the World or the assets. See docs/scene-files.md, "glTF import".
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.hpp"
#include "engine/ecs/entity.hpp"

namespace fovea::ecs {
class World;
}

namespace fovea::scene {

struct SceneAssets;

struct GltfImportOptions {
  // The glTF scene's root nodes become children of this entity (e.g. one that
  // carries the transform a scene file gives the glTF); null: they are roots.
  ecs::Entity parent = ecs::nullEntity;
};

struct GltfImportResult {
  std::vector<ecs::Entity> roots;  // entities of the scene's root nodes
  std::size_t nodeCount = 0;
  std::size_t meshRendererCount = 0;  // one per triangle primitive drawn
  std::size_t triangleCount = 0;
  std::size_t lightCount = 0;
  std::size_t cameraCount = 0;
  std::vector<std::string> warnings;  // also logged
};

core::Result<GltfImportResult> importGltf(const std::filesystem::path& file, ecs::World& world,
                                          SceneAssets& assets,
                                          const GltfImportOptions& options = {});
// The same from a .gltf or .glb in memory (e.g. a download, or a fuzzer's
// input); `name` stands for the file in messages. External files are not
// read: buffers and images must be data: URIs or the .glb BIN chunk.
core::Result<GltfImportResult> importGltfFromMemory(std::string_view bytes, const std::string& name,
                                                    ecs::World& world, SceneAssets& assets,
                                                    const GltfImportOptions& options = {});

}  // namespace fovea::scene
