// One glTF triangle primitive into a MeshData.
#include <cmath>
#include <numeric>

#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {
namespace {

// Index of the first non-finite value, or values.size().
std::size_t firstNonFinite(const std::vector<float>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) return i;
  }
  return values.size();
}

core::Result<std::vector<float>> readAttribute(const Source& source,
                                               const tinygltf::Primitive& primitive,
                                               const std::string& name, int type,
                                               const std::string& where, std::size_t vertexCount) {
  const int accessor = primitive.attributes.at(name);
  auto values = readFloats(source, accessor, type, where + " " + name);
  if (!values) return values;
  const std::size_t components = type == TINYGLTF_TYPE_VEC2 ? 2 : 3;
  if (vertexCount != 0 && values->size() != vertexCount * components) {
    return core::fail(source.file, ": ", where, " ", name, ": ", values->size() / components,
                      " elements, but POSITION has ", vertexCount);
  }
  if (const std::size_t bad = firstNonFinite(*values); bad != values->size()) {
    return core::fail(source.file, ": ", where, " ", name, " (accessor ", accessor, "): element ",
                      bad / components, " component ", bad % components, " is ", (*values)[bad],
                      ", expected a finite number");
  }
  return values;
}

}  // namespace

core::Result<MeshData> convertPrimitive(const Source& source, int meshIndex, int primitiveIndex) {
  const tinygltf::Mesh& mesh = source.model.meshes[meshIndex];
  const tinygltf::Primitive& primitive = mesh.primitives[primitiveIndex];
  const std::string where =
      describe("mesh", meshIndex, mesh.name) + core::concat(" primitive ", primitiveIndex);

  if (!primitive.attributes.contains("POSITION")) {
    return core::fail(source.file, ": ", where, ": no POSITION attribute");
  }
  auto positions = readAttribute(source, primitive, "POSITION", TINYGLTF_TYPE_VEC3, where, 0);
  if (!positions) return std::unexpected(positions.error());
  const std::size_t vertexCount = positions->size() / 3;

  MeshData data;
  data.name =
      mesh.primitives.size() == 1 ? mesh.name : core::concat(mesh.name, "/", primitiveIndex);
  data.vertices.resize(vertexCount);
  for (std::size_t v = 0; v < vertexCount; ++v) {
    data.vertices[v].position = {(*positions)[3 * v], (*positions)[3 * v + 1],
                                 (*positions)[3 * v + 2]};
  }

  const bool hasNormals = primitive.attributes.contains("NORMAL");
  if (hasNormals) {
    auto normals =
        readAttribute(source, primitive, "NORMAL", TINYGLTF_TYPE_VEC3, where, vertexCount);
    if (!normals) return std::unexpected(normals.error());
    for (std::size_t v = 0; v < vertexCount; ++v) {
      const glm::dvec3 n{(*normals)[3 * v], (*normals)[3 * v + 1], (*normals)[3 * v + 2]};
      // glTF requires unit normals; renormalise what exporters round. In
      // double: the length of a float vector of 1e20s overflows float.
      const double length = glm::length(n);
      data.vertices[v].normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  }
  if (primitive.attributes.contains("TEXCOORD_0")) {
    auto uvs =
        readAttribute(source, primitive, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, where, vertexCount);
    if (!uvs) return std::unexpected(uvs.error());
    for (std::size_t v = 0; v < vertexCount; ++v) {
      data.vertices[v].uv = {(*uvs)[2 * v], (*uvs)[2 * v + 1]};
    }
    data.hasUvs = true;
  }

  if (primitive.indices >= 0) {
    auto indices = readIndices(source, primitive.indices, where + " indices");
    if (!indices) return std::unexpected(indices.error());
    data.indices = std::move(*indices);
  } else {
    data.indices.resize(vertexCount);
    std::iota(data.indices.begin(), data.indices.end(), 0u);
  }
  if (data.indices.size() % 3 != 0) {
    return core::fail(source.file, ": ", where, ": ", data.indices.size(),
                      " indices, expected a multiple of 3 for triangles");
  }
  for (std::size_t i = 0; i < data.indices.size(); ++i) {
    if (data.indices[i] >= vertexCount) {
      return core::fail(source.file, ": ", where, ": index ", i, " is ", data.indices[i],
                        ", past the vertex count ", vertexCount);
    }
  }

  if (!hasNormals) computeAreaWeightedNormals(data);
  computeBounds(data);
  return data;
}

}  // namespace fovea::scene::gltf
