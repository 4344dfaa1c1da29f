#include "tools/assets/mesh_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include <zlib.h>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>

#include "engine/core/file.hpp"
#include "tools/assets/off_reader.hpp"
#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {
namespace {

constexpr std::int64_t kInvalidIndex = -1;

// The sizes `fovea bake` accepts, checked before OpenMesh or zlib allocate.
// Elements: 2^25 = 33,554,432 vertices or faces, above the largest scanned
// models in common use (Stanford's Lucy: 14 million vertices, 28 million
// triangles); the soup keeps about 60 bytes a face, so 2 GB at the limit.
constexpr std::size_t kMaxMeshElements = std::size_t(1) << 25;
// Bytes, of the file and of a .gz's decompressed text: a binary PLY at the
// element limit (12 bytes a vertex, 13 a triangle) is 0.8 GiB.
constexpr std::size_t kMaxMeshFileBytes = std::size_t(1) << 30;

// Records every polygon exactly as the file lists it, instead of letting
// OpenMesh's ImporterT build a halfedge mesh: ImporterT silently drops faces
// with repeated vertices and splits non-manifold ones, and cleaning wants to
// count both. Vertices still go into the PointStore through ImporterT.
class SoupImporter : public OpenMesh::IO::ImporterT<PointStore> {
 public:
  // `maxElements`: the most vertices, edges or faces the file can hold.
  SoupImporter(PointStore& store, std::vector<std::vector<std::int64_t>>& polygons,
               std::size_t maxElements)
      : ImporterT(store), polygons_(polygons), maxElements_(maxElements) {}

  // OpenMesh reserves what the header it parsed says; where it misparses one
  // (an OFF header with a "# comment" line gave 8 GB) that is garbage. Every
  // element takes at least a byte of the file, so reserve no more than that.
  void reserve(unsigned int nV, unsigned int nE, unsigned int nF) override {
    const auto capped = [&](unsigned int n) {
      return static_cast<unsigned int>(std::min<std::size_t>(n, maxElements_));
    };
    ImporterT::reserve(capped(nV), capped(nE), capped(nF));
  }

  using ImporterT::add_face;
  OpenMesh::FaceHandle add_face(const VHandles& indices) override {
    std::vector<std::int64_t> polygon;
    polygon.reserve(indices.size());
    for (const auto& vh : indices) polygon.push_back(vh.idx() < 0 ? kInvalidIndex : vh.idx());
    polygons_.push_back(std::move(polygon));
    return OpenMesh::FaceHandle();  // no halfedge face exists yet
  }
  // Per-corner data needs a halfedge face, which this importer does not build.
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                          const std::vector<OpenMesh::Vec2f>&) override {}
  void add_face_texcoords(OpenMesh::FaceHandle, OpenMesh::VertexHandle,
                          const std::vector<OpenMesh::Vec3f>&) override {}
  size_t n_faces() const override { return polygons_.size(); }

 private:
  std::vector<std::vector<std::int64_t>>& polygons_;
  std::size_t maxElements_;
};

// OpenMesh reports problems on its own streams; the pipeline reports them as
// Result errors instead, so the streams are muted while a file is read.
class MutedOpenMeshStreams {
 public:
  MutedOpenMeshStreams() {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~MutedOpenMeshStreams() {
    omerr().enable();
    omlog().enable();
    omout().enable();
  }
  MutedOpenMeshStreams(const MutedOpenMeshStreams&) = delete;
  MutedOpenMeshStreams& operator=(const MutedOpenMeshStreams&) = delete;
};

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

// The element counts a header declares, to detect files cut short: OpenMesh's
// ASCII readers stop quietly at the end of the data.
struct DeclaredCounts {
  std::optional<std::size_t> vertices;
  std::optional<std::size_t> faces;
  std::vector<std::size_t> others;  // a PLY's other elements (edges, materials, ...)
};

bool isPlyScalarType(const std::string& type) {
  for (const char* known :
       {"char", "uchar", "short", "ushort", "int", "uint", "float", "double", "int8", "uint8",
        "int16", "uint16", "int32", "uint32", "float32", "float64"})
    if (type == known) return true;
  return false;
}

// Also checks each header line's shape and requires end_header: OpenMesh's
// PLY reader loops forever on a header that never ends, or on an element or
// property line it cannot parse (both found by fuzz_mesh).
core::Result<DeclaredCounts> plyHeaderCounts(const std::filesystem::path& path,
                                             const std::string& bytes) {
  constexpr std::size_t kHeaderLimit = 64 * 1024;
  DeclaredCounts counts;
  bool sawFormat = false, sawElement = false;
  std::vector<std::string> elementNames;
  std::istringstream in(bytes.substr(0, std::min<std::size_t>(bytes.size(), kHeaderLimit)));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto fail = [&](const char* expected) {
      return core::fail(path.string(), ": PLY header line ", number, ": expected ", expected,
                        ", found \"", line.substr(0, 60), "\"");
    };
    if (!std::all_of(line.begin(), line.end(),
                     [](unsigned char c) { return std::isprint(c) || c == '\t'; }))
      return fail("printable text");
    std::istringstream words(line);
    std::string keyword, name;
    words >> keyword;
    if (keyword == "end_header") {
      // OpenMesh loops on a header without a format line or without vertices
      // (found by fuzz_mesh: a mangled format line and no element lines).
      if (!sawFormat) return fail("a format line before end_header");
      if (!counts.vertices) return fail("an element vertex line before end_header");
      return counts;
    }
    if (keyword == "format") {
      std::string encoding, version, extra;
      if (sawFormat || !(words >> encoding >> version) || (words >> extra) ||
          (encoding != "ascii" && encoding != "binary_little_endian" &&
           encoding != "binary_big_endian") ||
          version != "1.0")
        return fail("one \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      sawFormat = true;
    } else if (keyword == "element") {
      sawElement = true;
      std::string countText, extra;
      if (!(words >> name >> countText) || (words >> extra) ||
          !std::all_of(countText.begin(), countText.end(),
                       [](unsigned char c) { return std::isdigit(c); }))
        return fail("element NAME COUNT");
      if (std::find(elementNames.begin(), elementNames.end(), name) != elementNames.end())
        return fail("each element once");
      elementNames.push_back(name);
      // A count that does not fit 64 bits reads as the largest, which
      // checkPlausible then refuses, instead of leaving it to OpenMesh. Every
      // element's count is checked there: OpenMesh reads them all (an
      // element "vertextex" of 2^64 looped, found by fuzz_mesh).
      std::size_t count = std::numeric_limits<std::size_t>::max();
      std::istringstream(countText) >> count;
      if (name == "vertex")
        counts.vertices = count;
      else if (name == "face")
        counts.faces = count;
      else
        counts.others.push_back(count);
    } else if (keyword == "property") {
      // OpenMesh loops on an unknown type or a list line without its name
      // ("property flat oz", "property list uchar int(vertex_indices").
      std::vector<std::string> rest;
      for (std::string word; words >> word;) rest.push_back(word);
      const bool isList = !rest.empty() && rest[0] == "list";
      const std::size_t types = isList ? 2 : 1, first = isList ? 1 : 0;
      bool valid = sawElement && rest.size() == first + types + 1;
      for (std::size_t t = first; valid && t < first + types; ++t) valid = isPlyScalarType(rest[t]);
      if (!valid)
        return fail(
            "after an element line, \"property TYPE NAME\" or \"property list "
            "COUNT_TYPE ITEM_TYPE NAME\" with PLY's types (char, uchar, short, ushort, "
            "int, uint, float, double, int8 ... float64)");
    } else if (keyword != "ply" && keyword != "comment" && keyword != "obj_info") {
      return fail("ply, format, comment, obj_info, element, property or end_header");
    }
  }
  return core::fail(path.string(), ": PLY header has no end_header line in its first ",
                    kHeaderLimit, " bytes (truncated or not a PLY file)");
}

// Every face corner starts with its vertex index (v, v/vt, v//vn, v/vt/vn):
// Debian's OpenMesh is built with assertions, and its OBJ reader aborts the
// program on a corner such as "/11/" (found by fuzz_mesh).
core::Result<void> checkObjFaces(const std::filesystem::path& path, const std::string& bytes) {
  std::istringstream in(bytes);
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line);
    std::string keyword, corner;
    words >> keyword;
    if (keyword != "f") continue;
    while (words >> corner) {
      if (!std::isdigit(static_cast<unsigned char>(corner[0])) && corner[0] != '-')
        return core::fail(path.string(), ": OBJ line ", number, ": face corner \"",
                          corner.substr(0, 30),
                          "\" has no vertex index; expected v, v/vt, v//vn or v/vt/vn");
    }
  }
  return {};
}

// Every vertex and face takes at least one byte, so larger counts in a header
// are garbage; OpenMesh would otherwise try to read billions of elements.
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

// A binary STL is an 80-byte header, a 32-bit triangle count and 50 bytes per
// triangle; a file whose size disagrees was cut short or is not one.
core::Result<void> checkStlSize(const std::filesystem::path& path, const std::string& bytes) {
  const bool ascii = bytes.rfind("solid", 0) == 0 && bytes.find("facet") != std::string::npos;
  if (ascii) {
    if (bytes.find("endsolid") == std::string::npos)
      return core::fail(path.string(), ": ASCII STL has no 'endsolid', the file is truncated");
    return {};
  }
  if (bytes.size() < 84)
    return core::fail(path.string(), ": ", bytes.size(),
                      " bytes, a binary STL needs at least 84 (header and triangle count)");
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, bytes.data() + 80, sizeof(triangles));
  const std::size_t expected = 84 + 50 * static_cast<std::size_t>(triangles);
  if (bytes.size() < expected)
    return core::fail(path.string(), ": binary STL declares ", triangles, " triangles (", expected,
                      " bytes) but the file has ", bytes.size(), " bytes");
  return {};
}

core::Result<void> checkDeclared(const std::filesystem::path& path, const DeclaredCounts& declared,
                                 std::size_t vertices, std::size_t faces) {
  if (declared.vertices && *declared.vertices != vertices)
    return core::fail(path.string(), ": header declares ", *declared.vertices, " vertices but ",
                      vertices, " were read (file truncated or malformed)");
  if (declared.faces && *declared.faces != faces)
    return core::fail(path.string(), ": header declares ", *declared.faces, " faces but ", faces,
                      " were read (file truncated or malformed)");
  return {};
}

core::Result<MeshSoup> toSoup(const std::filesystem::path& path, const PointStore& store,
                              const std::vector<std::vector<std::int64_t>>& polygons) {
  MeshSoup soup;
  soup.positions.reserve(store.n_vertices());
  for (const auto vh : store.vertices()) {
    const auto& p = store.point(vh);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return core::fail(path.string(), ": vertex ", vh.idx(), " is (", p[0], ", ", p[1], ", ", p[2],
                        "), expected finite coordinates");
    soup.positions.emplace_back(p[0], p[1], p[2]);
  }
  const auto vertexCount = static_cast<std::int64_t>(soup.positions.size());
  soup.polygons.reserve(polygons.size());
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    std::vector<std::uint32_t> polygon;
    polygon.reserve(polygons[f].size());
    for (const auto index : polygons[f]) {
      if (index < 0 || index >= vertexCount)
        return core::fail(path.string(), ": face ", f, " refers to vertex ", index,
                          ", expected an index below the vertex count ", vertexCount);
      polygon.push_back(static_cast<std::uint32_t>(index));
    }
    soup.polygons.push_back(std::move(polygon));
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

  DeclaredCounts declared;
  if (extension == ".ply") {
    if (bytes.rfind("ply", 0) != 0)
      return core::fail(path.string(), ": does not start with 'ply', not a PLY file");
    auto counts = plyHeaderCounts(path, bytes);
    if (!counts) return std::unexpected(counts.error());
    declared = *counts;
  } else if (extension == ".off") {
    auto counts = readOffHeader(path, bytes);
    if (!counts) return std::unexpected(counts.error());
    declared = {counts->vertices, counts->faces, {}};
  } else if (extension == ".obj") {
    if (auto ok = checkObjFaces(path, bytes); !ok) return std::unexpected(ok.error());
  } else if (extension == ".stl") {
    if (auto ok = checkStlSize(path, bytes); !ok) return std::unexpected(ok.error());
  }

  if (auto ok = checkPlausible(path, declared, bytes.size()); !ok)
    return std::unexpected(ok.error());

  PointStore store;
  std::vector<std::vector<std::int64_t>> polygons;
  SoupImporter importer(store, polygons, bytes.size());
  OpenMesh::IO::Options options;
  bool read = false;
  if (extension == ".off") {
    if (auto ok = readOffBody(path, bytes, store, polygons); !ok)
      return std::unexpected(ok.error());
    read = true;
  } else {
    MutedOpenMeshStreams muted;
    std::istringstream in(bytes, std::ios::binary);
    read = OpenMesh::IO::IOManager().read(in, extension.substr(1), importer, options);
  }
  if (!read)
    return core::fail(path.string(), ": OpenMesh's ", extension.substr(1),
                      " reader could not parse the file (corrupt or not a ", extension.substr(1),
                      " mesh)");
  if (auto ok = checkDeclared(path, declared, store.n_vertices(), polygons.size()); !ok)
    return std::unexpected(ok.error());
  if (store.n_vertices() == 0 || polygons.empty())
    return core::fail(path.string(), ": contains ", store.n_vertices(), " vertices and ",
                      polygons.size(), " faces, expected a mesh with faces");
  return toSoup(path, store, polygons);
}

}  // namespace fovea::assets
