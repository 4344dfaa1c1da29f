#pragma once
// Internal to the glTF importer (tinygltf stays inside scene/gltf*): the
// loaded model with the name of its file, and the conversions from it.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "engine/core/result.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh_data.hpp"
#include "engine/scene/texture_data.hpp"

namespace fovea::scene::gltf {

struct Source {
  std::string file;  // as given, for messages
  tinygltf::Model model;
  std::vector<std::string> warnings;
};

// Reads and parses the file; checks the .glb container (magic, version,
// total length, chunk lengths) before tinygltf sees it.
core::Result<Source> loadModel(const std::filesystem::path& file);
// The same from bytes in memory; `name` stands for the file in messages (its
// extension, or the "glTF" magic, says .glb). Only data: URIs and the .glb
// BIN chunk are read: an external buffer or image is an error.
core::Result<Source> loadModelFromMemory(std::string_view bytes, const std::string& name);

// The sizes fovea accepts, checked before anything that large is allocated.
// A .glb or .gltf file: tinygltf takes its size as an unsigned int and copies
// the binary chunk, so memory is about twice the file; fovea's own assets
// (cathedral.glb, the baked dragon) are a few MB.
constexpr std::uintmax_t kMaxGltfFileBytes = std::uintmax_t(1) << 30;
// One accessor's elements: 2^24 = 16,777,216, 19 times the Stanford dragon's
// 871,414 vertices; a VEC3 float accessor of that many is 201 MB.
constexpr std::size_t kMaxAccessorElements = std::size_t(1) << 24;
// An image: 16384 a side is the smallest GL_MAX_TEXTURE_SIZE GL 4.5 allows,
// so every driver can hold one; 8192 x 8192 pixels in all is 256 MiB as RGBA8
// (512 MiB at 16 bits a channel, as stb_image decodes it first).
constexpr int kMaxImageSidePx = 16384;
constexpr std::uint64_t kMaxImagePixels = std::uint64_t(8192) * 8192;

// Makes `loader` read each image's header first and refuse one larger than
// the limits above, before tinygltf's decoder allocates its pixels.
void refuseHugeImages(tinygltf::TinyGLTF& loader);

// "accessor 3 (\"name\")" and the like, for messages.
std::string describe(const char* kind, int index, const std::string& name);

// Accessor `index` as count × components(type) floats; integer components
// are normalised when the accessor says so, sparse values are applied.
// `usage` says who reads it ("mesh 0 primitive 1 POSITION").
core::Result<std::vector<float>> readFloats(const Source& source, int index, int expectedType,
                                            const std::string& usage);
// An index accessor (SCALAR of unsigned byte, short or int) as uint32.
core::Result<std::vector<std::uint32_t>> readIndices(const Source& source, int index,
                                                     const std::string& usage);

// A triangle primitive as a MeshData, validated (finite values, indices
// below the vertex count, whole triangles); missing normals are computed.
core::Result<MeshData> convertPrimitive(const Source& source, int meshIndex, int primitiveIndex);

// Image `index` as RGBA8.
core::Result<TextureData> convertImage(const Source& source, int index);
// Material `index` (its base-colour texture as the image index it uses, or -1).
core::Result<Material> convertMaterial(const Source& source, int index, int& baseColorImage);

}  // namespace fovea::scene::gltf
