#pragma once
// Reads a .glb back for the tests through tinygltf's own loader, independent
// of the writer under test and of the engine's importer: nodes with their
// triangles as plain arrays, and the KHR_lights_punctual lights.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace fovea::testing {

struct ReadNode {
  std::string name;
  int material = -1;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;
};

struct ReadLight {
  std::string name;  // the node's name
  std::string type;
  glm::vec3 position{0.0f};
  double intensity = 0.0;
};

struct ReadGlb {
  bool ok = false;
  std::string error;
  std::vector<ReadNode> nodes;  // nodes with a mesh
  std::vector<ReadLight> lights;
  std::size_t materialCount = 0;
  std::size_t triangleCount() const;
  const ReadNode* node(const std::string& name) const;
};

ReadGlb readGlb(const std::string& path);
ReadGlb readGlbBytes(const std::string& bytes);

}  // namespace fovea::testing
