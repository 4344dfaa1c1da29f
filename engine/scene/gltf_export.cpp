#include "engine/scene/gltf_export.hpp"

#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include <tiny_gltf.h>

#include "engine/core/file.hpp"

namespace fovea::scene {
namespace {

constexpr int kArrayBuffer = 34962;         // GL_ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL_ELEMENT_ARRAY_BUFFER

bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }

core::Result<void> validateMesh(const std::string& where, const ExportMesh& mesh) {
  const std::size_t count = mesh.positions.size();
  if (count == 0 && mesh.indices.empty()) return {};
  if (mesh.indices.empty() || mesh.indices.size() % 3 != 0)
    return core::fail(where, ": has ", mesh.indices.size(),
                      " indices, expected a non-zero multiple of 3 (a triangle list)");
  if (mesh.normals.size() != count)
    return core::fail(where, ": has ", mesh.normals.size(), " normals for ", count,
                      " positions, expected one per position");
  if (!mesh.uvs.empty() && mesh.uvs.size() != count)
    return core::fail(where, ": has ", mesh.uvs.size(), " uvs for ", count,
                      " positions, expected none or one per position");
  for (std::size_t i = 0; i < count; ++i) {
    if (!finite(mesh.positions[i]))
      return core::fail(where, ": position ", i, " is not finite, expected finite coordinates");
    const float length = glm::length(mesh.normals[i]);
    if (!std::isfinite(length) || std::abs(length - 1.0f) > 1e-3f)
      return core::fail(where, ": normal ", i, " has length ", length, ", expected 1");
    if (!mesh.uvs.empty() && !finite(mesh.uvs[i]))
      return core::fail(where, ": uv ", i, " is not finite");
  }
  for (std::size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= count)
      return core::fail(where, ": index ", i, " is ", mesh.indices[i], ", the mesh has ", count,
                        " vertices");
  return {};
}

// Appends raw little-endian bytes to the buffer and returns a view on them.
// Every element here is 4-byte aligned, so views stay aligned without padding.
template <class T>
int appendView(tinygltf::Model& model, const std::vector<T>& data, int target) {
  auto& bytes = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = bytes.size();
  view.byteLength = data.size() * sizeof(T);
  view.target = target;
  const auto* begin = reinterpret_cast<const unsigned char*>(data.data());
  bytes.insert(bytes.end(), begin, begin + view.byteLength);
  model.bufferViews.push_back(std::move(view));
  return static_cast<int>(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, int componentType, int type, std::size_t count,
                std::vector<double> minValues = {}, std::vector<double> maxValues = {}) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.componentType = componentType;
  accessor.type = type;
  accessor.count = count;
  accessor.minValues = std::move(minValues);
  accessor.maxValues = std::move(maxValues);
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size() - 1);
}

int addMesh(tinygltf::Model& model, const std::string& name, const ExportMesh& mesh, int material) {
  // glTF requires min and max on POSITION.
  glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const auto& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = material;
  const std::size_t count = mesh.positions.size();
  primitive.attributes["POSITION"] = addAccessor(
      model, appendView(model, mesh.positions, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
      TINYGLTF_TYPE_VEC3, count, {lo.x, lo.y, lo.z}, {hi.x, hi.y, hi.z});
  primitive.attributes["NORMAL"] =
      addAccessor(model, appendView(model, mesh.normals, kArrayBuffer),
                  TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, count);
  if (!mesh.uvs.empty())
    primitive.attributes["TEXCOORD_0"] =
        addAccessor(model, appendView(model, mesh.uvs, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                    TINYGLTF_TYPE_VEC2, count);
  primitive.indices =
      addAccessor(model, appendView(model, mesh.indices, kElementArrayBuffer),
                  TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
  tinygltf::Mesh gltfMesh;
  gltfMesh.name = name;
  gltfMesh.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(gltfMesh));
  return static_cast<int>(model.meshes.size() - 1);
}

void setTransform(tinygltf::Node& node, const ExportTransform& t) {
  // Identity parts are left out, as glTF's defaults.
  if (t.translation != glm::vec3(0.0f))
    node.translation = {t.translation.x, t.translation.y, t.translation.z};
  if (t.rotation != glm::quat(1.0f, 0.0f, 0.0f, 0.0f))
    node.rotation = {t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w};
  if (t.scale != glm::vec3(1.0f)) node.scale = {t.scale.x, t.scale.y, t.scale.z};
}

tinygltf::Material toGltf(const ExportMaterial& m) {
  tinygltf::Material material;
  material.name = m.name;
  material.pbrMetallicRoughness.baseColorFactor = {m.baseColor.x, m.baseColor.y, m.baseColor.z,
                                                   m.baseColor.w};
  material.pbrMetallicRoughness.metallicFactor = m.metallic;
  material.pbrMetallicRoughness.roughnessFactor = m.roughness;
  material.emissiveFactor = {m.emissive.x, m.emissive.y, m.emissive.z};
  if (m.baseColor.w < 1.0f) material.alphaMode = "BLEND";
  return material;
}

}  // namespace

core::Result<void> validateExportScene(const ExportScene& scene) {
  std::set<std::string> names;
  auto checkName = [&](const std::string& kind, std::size_t index,
                       const std::string& name) -> core::Result<void> {
    if (name.empty()) return core::fail(kind, " ", index, ": has no name, expected a unique name");
    if (!names.insert(name).second)
      return core::fail(kind, " ", index, ": name '", name, "' is already used");
    return {};
  };
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const auto& m = scene.materials[i];
    if (!finite(m.baseColor) || !finite(m.emissive) || !std::isfinite(m.metallic) ||
        !std::isfinite(m.roughness))
      return core::fail("material ", i, " '", m.name, "': a factor is not finite");
  }
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const auto& node = scene.nodes[i];
    if (auto ok = checkName("node", i, node.name); !ok) return ok;
    const std::string where = core::concat("node '", node.name, "'");
    if (node.material < -1 || node.material >= static_cast<int>(scene.materials.size()))
      return core::fail(where, ": material ", node.material, ", the scene has ",
                        scene.materials.size(), " materials");
    const auto& t = node.transform;
    if (!finite(t.translation) || !finite(t.scale) ||
        !finite(glm::vec4(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w)))
      return core::fail(where, ": transform is not finite");
    if (auto ok = validateMesh(where, node.mesh); !ok) return ok;
  }
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const auto& light = scene.lights[i];
    if (auto ok = checkName("light", i, light.name); !ok) return ok;
    if (!finite(light.position) || !finite(light.color) || !std::isfinite(light.intensityCd) ||
        light.intensityCd < 0.0f || !std::isfinite(light.rangeM) || light.rangeM < 0.0f)
      return core::fail("light '", light.name,
                        "': expected finite position and colour, intensity >= 0 and range >= 0");
  }
  return {};
}

core::Result<std::string> encodeGlb(const ExportScene& scene) {
  if (auto ok = validateExportScene(scene); !ok) return core::prefixed(ok.error(), "glTF export: ");

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = scene.generator;
  model.buffers.emplace_back();  // one buffer, written as the GLB BIN chunk
  for (const auto& m : scene.materials) model.materials.push_back(toGltf(m));

  tinygltf::Scene gltfScene;
  gltfScene.name = "scene";
  for (const auto& node : scene.nodes) {
    tinygltf::Node gltfNode;
    gltfNode.name = node.name;
    if (!node.mesh.indices.empty())
      gltfNode.mesh = addMesh(model, node.name, node.mesh, node.material);
    setTransform(gltfNode, node.transform);
    model.nodes.push_back(std::move(gltfNode));
    gltfScene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  for (const auto& light : scene.lights) {
    tinygltf::Light gltfLight;
    gltfLight.name = light.name;
    gltfLight.type = "point";
    gltfLight.color = {light.color.x, light.color.y, light.color.z};
    gltfLight.intensity = light.intensityCd;
    gltfLight.range = light.rangeM;
    model.lights.push_back(std::move(gltfLight));

    tinygltf::Node gltfNode;
    gltfNode.name = light.name;
    gltfNode.translation = {light.position.x, light.position.y, light.position.z};
    tinygltf::Value::Object reference;
    reference["light"] = tinygltf::Value(static_cast<int>(model.lights.size() - 1));
    gltfNode.extensions["KHR_lights_punctual"] = tinygltf::Value(reference);
    model.nodes.push_back(std::move(gltfNode));
    gltfScene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  if (model.buffers[0].data.empty()) model.buffers.clear();  // a scene of lights only
  if (!scene.lights.empty()) model.extensionsUsed.push_back("KHR_lights_punctual");
  model.scenes.push_back(std::move(gltfScene));
  model.defaultScene = 0;

  std::ostringstream bytes(std::ios::binary);
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, bytes, /*prettyPrint=*/false, /*writeBinary=*/true))
    return core::fail("glTF export: tinygltf could not serialise the scene");
  return std::move(bytes).str();
}

core::Result<void> writeGlb(const std::filesystem::path& path, const ExportScene& scene) {
  auto bytes = encodeGlb(scene);
  if (!bytes) return core::prefixed(bytes.error(), path.string() + ": ");
  return core::writeFileAtomic(path, *bytes);
}

}  // namespace fovea::scene
