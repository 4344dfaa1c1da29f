// Reading a .gltf or .glb file into a tinygltf::Model.
#include <cstring>
#include <limits>
#include <string>
#include <string_view>

#include "engine/core/file.hpp"
#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {
namespace {

constexpr std::uint32_t glbMagic = 0x46546C67;       // "glTF"
constexpr std::uint32_t jsonChunkType = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t binChunkType = 0x004E4942;   // "BIN\0"
constexpr std::size_t glbHeaderBytes = 12;
constexpr std::size_t chunkHeaderBytes = 8;

std::uint32_t readU32(std::string_view bytes, std::size_t offset) {
  std::uint32_t value;
  std::memcpy(&value, bytes.data() + offset, sizeof value);  // glb is little-endian, so is x86
  return value;
}

// The container checks tinygltf does loosely or not at all, with messages
// that say what was found.
core::Result<void> checkGlbContainer(const std::string& file, std::string_view bytes) {
  if (bytes.size() < glbHeaderBytes + chunkHeaderBytes) {
    return core::fail(file, ": .glb is ", bytes.size(), " bytes, shorter than the ",
                      glbHeaderBytes + chunkHeaderBytes, "-byte header (truncated?)");
  }
  if (readU32(bytes, 0) != glbMagic) {
    return core::fail(file, ": not a .glb: the first 4 bytes are not \"glTF\"");
  }
  const std::uint32_t version = readU32(bytes, 4);
  if (version != 2) return core::fail(file, ": .glb version ", version, ", expected 2");
  const std::uint32_t declared = readU32(bytes, 8);
  if (declared != bytes.size()) {
    return core::fail(file, ": .glb header says the file is ", declared, " bytes, but it is ",
                      bytes.size(), " bytes (truncated or padded)");
  }
  std::size_t offset = glbHeaderBytes;
  for (int chunk = 0; offset < bytes.size(); ++chunk) {
    if (bytes.size() - offset < chunkHeaderBytes) {
      return core::fail(file, ": .glb chunk ", chunk, " at byte ", offset, ": only ",
                        bytes.size() - offset, " bytes left for its 8-byte header");
    }
    const std::uint32_t length = readU32(bytes, offset);
    const std::uint32_t type = readU32(bytes, offset + 4);
    if (chunk == 0 && type != jsonChunkType) {
      return core::fail(file, ": .glb chunk 0 must be JSON, found type 0x", std::hex, type);
    }
    if (chunk > 0 && type != binChunkType) {
      return core::fail(file, ": .glb chunk ", chunk, " has type 0x", std::hex, type,
                        ", expected BIN (0x4E4942)");
    }
    if (length > bytes.size() - offset - chunkHeaderBytes) {
      return core::fail(file, ": .glb chunk ", chunk, " declares ", length, " bytes but only ",
                        bytes.size() - offset - chunkHeaderBytes, " follow");
    }
    offset += chunkHeaderBytes + length;
  }
  return {};
}

bool isGlb(const std::string& name, std::string_view bytes) {
  return std::filesystem::path(name).extension() == ".glb" ||
         (bytes.size() >= 4 && readU32(bytes, 0) == glbMagic);
}

// Bytes from memory may not reach into the file system: a buffer or image
// URI that is not a data: URI fails with this message instead of being read.
bool refuseExternalFile(std::vector<unsigned char>*, std::string* error, const std::string& uri,
                        void*) {
  if (error)
    *error += "\"" + uri +
              "\" is an external file; a glTF read from memory may only use data: URIs and the "
              ".glb BIN chunk\n";
  return false;
}
// Every file "exists", so that tinygltf asks refuseExternalFile, whose
// message says why it is not read (rather than "File not found").
bool anyFileExists(const std::string&, void*) { return true; }
std::string pathAsGiven(const std::string& path, void*) { return path; }
bool refuseWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

core::Result<Source> parseModel(const std::string& name, std::string_view bytes,
                                const std::string& baseDir, bool fromMemory) {
  Source source;
  source.file = name;
  if (bytes.empty()) return core::fail(source.file, ": file is empty, expected glTF");
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    return core::fail(source.file, ": ", bytes.size(), " bytes, more than tinygltf reads (4 GiB)");

  tinygltf::TinyGLTF loader;
  refuseHugeImages(loader);
  if (fromMemory) {
    loader.SetFsCallbacks({.FileExists = anyFileExists,
                           .ExpandFilePath = pathAsGiven,
                           .ReadWholeFile = refuseExternalFile,
                           .WriteWholeFile = refuseWrite,
                           .user_data = nullptr});
  }
  std::string error;
  std::string warning;
  bool ok;
  if (isGlb(name, bytes)) {
    if (auto checked = checkGlbContainer(source.file, bytes); !checked) {
      return std::unexpected(checked.error());
    }
    ok = loader.LoadBinaryFromMemory(&source.model, &error, &warning,
                                     reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), baseDir);
  } else {
    ok = loader.LoadASCIIFromString(&source.model, &error, &warning, bytes.data(),
                                    static_cast<unsigned int>(bytes.size()), baseDir);
  }
  if (!warning.empty()) source.warnings.push_back(source.file + ": " + warning);
  if (!ok) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    return core::fail(source.file, ": ", error.empty() ? "tinygltf could not parse it" : error);
  }
  return source;
}

}  // namespace

std::string describe(const char* kind, int index, const std::string& name) {
  return name.empty() ? core::concat(kind, " ", index)
                      : core::concat(kind, " ", index, " (\"", name, "\")");
}

core::Result<Source> loadModel(const std::filesystem::path& path) {
  auto bytes = core::readTextFile(path, kMaxGltfFileBytes, "glTF",
                                  "memory holds the file and tinygltf's copy of its buffers");
  if (!bytes) return std::unexpected(bytes.error());
  return parseModel(path.string(), *bytes, path.parent_path().string(), false);
}

core::Result<Source> loadModelFromMemory(std::string_view bytes, const std::string& name) {
  return parseModel(name, bytes, "", true);
}

}  // namespace fovea::scene::gltf
