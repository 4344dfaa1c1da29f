#pragma once
// Writing binary glTF 2.0 (.glb) from a plain description of a scene: named
// nodes with one triangle mesh each, metallic-roughness materials and point
// lights (KHR_lights_punctual). The asset pipeline (`fovea bake`,
// `fovea cathedral`) uses it; tinygltf stays inside scene/gltf*.
//
// The same ExportScene always gives the same bytes: nothing time- or
// address-dependent goes into the file, so generated assets can be compared
// byte for byte.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/core/result.hpp"

namespace fovea::scene {

struct ExportMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;      // one unit normal per position
  std::vector<glm::vec2> uvs;          // empty, or one per position
  std::vector<std::uint32_t> indices;  // triangle list, counter-clockwise = front
};

struct ExportMaterial {
  std::string name;
  glm::vec4 baseColor{1.0f};  // linear RGBA
  float metallic = 0.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};  // linear RGB, for candle flames and lamps
};

struct ExportTransform {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 scale{1.0f};
};

// A node with a mesh; an empty mesh makes a node without one (a marker).
struct ExportNode {
  std::string name;
  ExportMesh mesh;
  int material = -1;  // index into ExportScene::materials, -1 = glTF default
  ExportTransform transform;
};

// A KHR_lights_punctual point light, written as its own node.
struct ExportPointLight {
  std::string name;
  glm::vec3 position{0.0f};
  glm::vec3 color{1.0f};     // linear RGB
  float intensityCd = 1.0f;  // candela, as KHR_lights_punctual defines it
  float rangeM = 0.0f;       // 0 = unlimited
};

struct ExportScene {
  std::string generator = "fovea";
  std::vector<ExportMaterial> materials;
  std::vector<ExportNode> nodes;
  std::vector<ExportPointLight> lights;
};

// Checks sizes, index ranges, finite values and material indices; the error
// names the node and the element (e.g. "node 'pew_3': index 17 is 52, the mesh
// has 40 vertices").
core::Result<void> validateExportScene(const ExportScene& scene);

// The .glb bytes of a valid scene.
core::Result<std::string> encodeGlb(const ExportScene& scene);

// Validates, encodes and writes atomically (a reader never sees half a file).
core::Result<void> writeGlb(const std::filesystem::path& path, const ExportScene& scene);

}  // namespace fovea::scene
