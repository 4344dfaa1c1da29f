#include "tools/assets/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include <zlib.h>

#include "engine/core/file.hpp"
#include "tools/assets/listed_mesh.hpp"
#include "tools/assets/obj_reader.hpp"
#include "tools/assets/off_reader.hpp"
#include "tools/assets/ply_header.hpp"
#include "tools/assets/ply_reader.hpp"
#include "tools/assets/stl_reader.hpp"

namespace fovea::assets {
namespace {

// The sizes `fovea bake` accepts (elements: kMaxMeshElements, listed_mesh.hpp).
// Bytes, of the file and of a .gz's decompressed text: a binary PLY at the
// element limit (12 bytes a vertex, 13 a triangle) is 0.8 GiB.
constexpr std::size_t kMaxMeshFileBytes = std::size_t(1) << 30;

std::string lowercase(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

core::Result<std::string> gunzip(const std::filesystem::path& path, const std::string& bytes) {
  if (bytes.size() < 2 || static_cast<unsigned char>(bytes[0]) != 0x1f ||
      static_cast<unsigned char>(bytes[1]) != 0x8b)
    return core::fail(path.string(), ": does not start with the gzip signature 1f 8b");
  z_stream stream{};
  if (inflateInit2(&stream, 16 + MAX_WBITS) != Z_OK)  // 16: expect a gzip wrapper
    return core::fail(path.string(), ": zlib could not start decompressing");
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  stream.avail_in = static_cast<uInt>(bytes.size());
  std::string out;
  char chunk[1 << 16];
  int status = Z_OK;
  while (status == Z_OK) {
    stream.next_out = reinterpret_cast<Bytef*>(chunk);
    stream.avail_out = sizeof(chunk);
    status = inflate(&stream, Z_NO_FLUSH);
    // A few bytes of gzip can stand for gigabytes: stop at the limit.
    if (out.size() + (sizeof(chunk) - stream.avail_out) > kMaxMeshFileBytes) {
      inflateEnd(&stream);
      return core::fail(path.string(), ": decompresses to more than ", kMaxMeshFileBytes,
                        " bytes; fovea accepts at most ", kMaxMeshFileBytes,
                        " bytes of mesh (a binary PLY of ", kMaxMeshElements,
                        " vertices and faces fits)");
    }
    out.append(chunk, sizeof(chunk) - stream.avail_out);
    if (status == Z_BUF_ERROR && stream.avail_in == 0) break;  // input ended early
  }
  const std::string message = stream.msg ? stream.msg : "";
  inflateEnd(&stream);
  if (status != Z_STREAM_END)
    return core::fail(path.string(), ": gzip data is ",
                      status == Z_BUF_ERROR ? "truncated (ends before the end of the stream)"
                                            : "corrupt: " + message,
                      ", after ", out.size(), " decompressed bytes");
  return out;
}

// The element counts a header declares, checked against the limits and the
// file's size before a reader allocates anything for them.
struct DeclaredCounts {
  std::optional<std::size_t> vertices;
  std::optional<std::size_t> faces;
  std::vector<std::size_t> others;  // a PLY's other elements (edges, materials, ...)
};

DeclaredCounts plyCounts(const PlyHeader& header) {
  DeclaredCounts counts;
  for (const auto& element : header.elements) {
    if (element.name == "vertex")
      counts.vertices = element.count;
    else if (element.name == "face")
      counts.faces = element.count;
    else
      counts.others.push_back(element.count);
  }
  return counts;
}

// Every vertex and face takes at least one byte, so larger counts in a header
// are garbage: refused here, before a reader loops over or reserves them.
core::Result<void> checkPlausible(const std::filesystem::path& path, const DeclaredCounts& counts,
                                  std::size_t size) {
  const std::size_t vertices = counts.vertices.value_or(0), faces = counts.faces.value_or(0);
  if (vertices > kMaxMeshElements || faces > kMaxMeshElements)
    return core::fail(path.string(), ": header declares ", vertices, " vertices and ", faces,
                      " faces; fovea accepts at most ", kMaxMeshElements, " of each (2^25)");
  if (vertices > size || faces > size || vertices + faces > size)
    return core::fail(path.string(), ": header declares ", vertices, " vertices and ", faces,
                      " faces, more than a file of ", size, " bytes can hold");
  std::size_t all = vertices + faces;
  for (const std::size_t other : counts.others) {
    if (other > size - all)
      return core::fail(path.string(), ": header declares an element of ", other,
                        " items besides its vertices and faces, more than a file of ", size,
                        " bytes can hold");
    all += other;
  }
  return {};
}

// The last checks, for every format: each reader already checked what it
// could say where (finite positions, indices of the vertices before them);
// this catches the rest (a PLY's faces before its vertices, OFF's indices).
core::Result<MeshSoup> toSoup(const std::filesystem::path& path, ListedMesh listed) {
  MeshSoup soup;
  for (std::size_t v = 0; v < listed.positions.size(); ++v) {
    const auto& p = listed.positions[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return core::fail(path.string(), ": vertex ", v, " is (", p.x, ", ", p.y, ", ", p.z,
                        "), expected finite coordinates");
  }
  soup.positions = std::move(listed.positions);
  const auto vertexCount = static_cast<std::int64_t>(soup.positions.size());
  soup.polygons.reserve(listed.polygons.size());
  for (std::size_t f = 0; f < listed.polygons.size(); ++f) {
    std::vector<std::uint32_t> polygon;
    polygon.reserve(listed.polygons[f].size());
    for (const auto index : listed.polygons[f]) {
      if (index < 0 || index >= vertexCount)
        return core::fail(path.string(), ": face ", f, " refers to vertex ", index,
                          ", expected an index below the vertex count ", vertexCount);
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    soup.polygons.push_back(std::move(polygon));
    std::vector<std::int64_t>().swap(listed.polygons[f]);  // the peak stays one copy
  }
  return soup;
}

}  // namespace

core::Result<MeshSoup> readMeshFile(const std::filesystem::path& path) {
  auto bytes = core::readTextFile(path, kMaxMeshFileBytes, "mesh",
                                  "a binary PLY of 2^25 vertices and faces fits");
  if (!bytes) return std::unexpected(bytes.error());
  return readMeshBytes(path, std::move(*bytes));
}

core::Result<MeshSoup> readMeshBytes(const std::filesystem::path& path, std::string bytes) {
  std::string name = lowercase(path.filename().string());
  const bool compressed = name.size() > 3 && name.ends_with(".gz");
  if (compressed) {
    name.resize(name.size() - 3);
    auto inflated = gunzip(path, bytes);
    if (!inflated) return std::unexpected(inflated.error());
    bytes = std::move(*inflated);
  }
  const std::string extension = std::filesystem::path(name).extension().string();
  if (extension != ".ply" && extension != ".obj" && extension != ".off" && extension != ".stl")
    return core::fail(path.string(), ": extension '", extension,
                      "' is not supported, expected .ply, .obj, .off or .stl (optionally .gz)");
  if (bytes.empty()) return core::fail(path.string(), ": file is empty");

  core::Result<ListedMesh> listed;
  if (extension == ".ply") {
    if (bytes.rfind("ply", 0) != 0)
      return core::fail(path.string(), ": does not start with 'ply', not a PLY file");
    auto header = readPlyHeader(path, bytes);
    if (!header) return std::unexpected(header.error());
    if (auto ok = checkPlausible(path, plyCounts(*header), bytes.size()); !ok)
      return std::unexpected(ok.error());
    listed = readPlyBody(path, bytes, *header);
  } else if (extension == ".off") {
    auto counts = readOffHeader(path, bytes);
    if (!counts) return std::unexpected(counts.error());
    if (auto ok = checkPlausible(path, {counts->vertices, counts->faces, {}}, bytes.size()); !ok)
      return std::unexpected(ok.error());
    listed = readOffBody(path, bytes);
  } else if (extension == ".obj") {
    listed = readObj(path, bytes);
  } else {
    listed = readStl(path, bytes);
  }
  if (!listed) return std::unexpected(listed.error());
  if (listed->positions.empty() || listed->polygons.empty())
    return core::fail(path.string(), ": contains ", listed->positions.size(), " vertices and ",
                      listed->polygons.size(), " faces, expected a mesh with faces");
  return toSoup(path, std::move(*listed));
}

}  // namespace fovea::assets
