#include "glb_reading.hpp"

#include <cstring>

#include <tiny_gltf.h>

namespace fovea::testing {
namespace {

// Copies a tightly packed or strided accessor into T elements.
template <class T>
std::vector<T> readAccessor(const tinygltf::Model& model, int index) {
  const auto& accessor = model.accessors.at(index);
  const auto& view = model.bufferViews.at(accessor.bufferView);
  const auto& buffer = model.buffers.at(view.buffer);
  const std::size_t stride = view.byteStride ? view.byteStride : sizeof(T);
  std::vector<T> out(accessor.count);
  for (std::size_t i = 0; i < accessor.count; ++i)
    std::memcpy(&out[i], buffer.data.data() + view.byteOffset + accessor.byteOffset + i * stride,
                sizeof(T));
  return out;
}

ReadGlb convert(const tinygltf::Model& model) {
  ReadGlb out;
  out.ok = true;
  out.materialCount = model.materials.size();
  for (const auto& node : model.nodes) {
    if (node.mesh >= 0) {
      for (const auto& primitive : model.meshes.at(node.mesh).primitives) {
        ReadNode read;
        read.name = node.name;
        read.material = primitive.material;
        read.positions = readAccessor<glm::vec3>(model, primitive.attributes.at("POSITION"));
        read.normals = readAccessor<glm::vec3>(model, primitive.attributes.at("NORMAL"));
        read.indices = readAccessor<std::uint32_t>(model, primitive.indices);
        out.nodes.push_back(std::move(read));
      }
    }
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext != node.extensions.end()) {
      const int light = ext->second.Get("light").GetNumberAsInt();
      ReadLight read;
      read.name = node.name;
      read.type = model.lights.at(light).type;
      read.intensity = model.lights.at(light).intensity;
      if (node.translation.size() == 3)
        read.position = glm::vec3(node.translation[0], node.translation[1], node.translation[2]);
      out.lights.push_back(read);
    }
  }
  return out;
}

}  // namespace

std::size_t ReadGlb::triangleCount() const {
  std::size_t count = 0;
  for (const auto& n : nodes) count += n.indices.size() / 3;
  return count;
}

const ReadNode* ReadGlb::node(const std::string& name) const {
  for (const auto& n : nodes)
    if (n.name == name) return &n;
  return nullptr;
}

ReadGlb readGlb(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadBinaryFromFile(&model, &error, &warning, path)) {
    ReadGlb failed;
    failed.error = error.empty() ? "tinygltf could not load " + path : error;
    return failed;
  }
  return convert(model);
}

ReadGlb readGlbBytes(const std::string& bytes) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string error, warning;
  if (!loader.LoadBinaryFromMemory(&model, &error, &warning,
                                   reinterpret_cast<const unsigned char*>(bytes.data()),
                                   static_cast<unsigned int>(bytes.size()))) {
    ReadGlb failed;
    failed.error = error.empty() ? "tinygltf could not load the bytes" : error;
    return failed;
  }
  return convert(model);
}

}  // namespace fovea::testing
