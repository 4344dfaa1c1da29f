#include "tools/assets/stl_reader.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tools/assets/text_lines.hpp"

namespace fovea::assets {
namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;  // 80 free bytes, then the triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;

// One vertex per distinct position. Keys are the coordinates' bits, with -0
// taken as 0 so that the two spellings of one point meet.
class VertexMerger {
 public:
  explicit VertexMerger(ListedMesh& mesh) : mesh_(mesh) {}
  std::int64_t index(const glm::dvec3& p) {
    Key key;
    for (int axis = 0; axis < 3; ++axis)
      key[static_cast<std::size_t>(axis)] =
          std::bit_cast<std::uint64_t>(p[axis] == 0.0 ? 0.0 : p[axis]);
    const auto [it, added] = indices_.try_emplace(key, std::ssize(mesh_.positions));
    if (added) mesh_.positions.push_back(p);
    return it->second;
  }

 private:
  using Key = std::array<std::uint64_t, 3>;
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::size_t h = 0;
      for (const auto v : k) h = (h ^ std::hash<std::uint64_t>{}(v)) * 0x100000001b3ull;
      return h;
    }
  };
  ListedMesh& mesh_;
  std::unordered_map<Key, std::int64_t, Hash> indices_;
};

float littleEndianFloat(const char* at) {
  std::array<unsigned char, 4> raw;
  std::memcpy(raw.data(), at, 4);
  if constexpr (std::endian::native == std::endian::big) std::reverse(raw.begin(), raw.end());
  return std::bit_cast<float>(raw);
}

std::uint32_t littleEndianCount(const std::string& bytes) {
  const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + 80);
  return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
         std::uint32_t(b[3]) << 24;
}

core::Result<ListedMesh> readBinary(const std::filesystem::path& path, const std::string& bytes,
                                    std::size_t triangles) {
  ListedMesh mesh;
  mesh.polygons.reserve(triangles);  // the exact size rule bounds it by the file
  VertexMerger merger(mesh);
  for (std::size_t t = 0; t < triangles; ++t) {
    const std::size_t record = kBinaryHeaderBytes + t * kBinaryTriangleBytes;
    std::vector<std::int64_t> polygon;
    polygon.reserve(3);
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const std::size_t at = record + 12 + corner * 12;  // after the normal
      const glm::dvec3 p(littleEndianFloat(bytes.data() + at),
                         littleEndianFloat(bytes.data() + at + 4),
                         littleEndianFloat(bytes.data() + at + 8));
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return core::fail(path.string(), ": byte ", at, ": triangle ", t, " corner ", corner,
                          " is (", p.x, ", ", p.y, ", ", p.z, "), expected finite coordinates");
      polygon.push_back(merger.index(p));
    }
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

core::Result<ListedMesh> readAscii(const std::filesystem::path& path, const std::string& bytes) {
  TextLines lines(bytes);
  std::vector<std::string_view> words;
  const auto fail = [&](const auto&... parts) {
    return core::fail(path.string(), ": line ", lines.number(), ": ", parts...);
  };
  // The next line, which must be exactly `statement` followed by `numbers`
  // numbers; false with the error set otherwise.
  core::Result<void> status;
  const auto statement = [&](std::initializer_list<std::string_view> keywords, std::size_t numbers,
                             double* values, const char* what) {
    if (!lines.next(words)) {
      status = core::fail(path.string(), ": file ends after line ", lines.number(),
                          " where ASCII STL needs ", what, " (truncated)");
      return false;
    }
    bool ok = words.size() == keywords.size() + numbers &&
              std::equal(keywords.begin(), keywords.end(), words.begin());
    for (std::size_t k = 0; ok && k < numbers; ++k)
      ok = parseWhole(words[keywords.size() + k], values[k]);
    if (!ok) status = fail("expected ", what, ", found '", words[0].substr(0, 30), "'");
    return ok;
  };

  ListedMesh mesh;
  VertexMerger merger(mesh);
  if (!lines.next(words) || words[0] != "solid")
    return core::fail(path.string(), ": ASCII STL does not start with 'solid [name]'");
  for (;;) {
    if (!lines.next(words))
      return core::fail(path.string(), ": file ends after line ", lines.number(),
                        " with no 'endsolid' (truncated)");
    if (words[0] == "endsolid") {
      if (!lines.next(words)) break;
      if (words[0] == "solid") continue;  // the next solid of the same file
      return fail("expected nothing or another 'solid' after 'endsolid', found '",
                  words[0].substr(0, 30), "'");
    }
    double normal[3];
    if (words.size() != 5 || words[0] != "facet" || words[1] != "normal" ||
        !parseWhole(words[2], normal[0]) || !parseWhole(words[3], normal[1]) ||
        !parseWhole(words[4], normal[2]))
      return fail("expected 'facet normal i j k' or 'endsolid', found '", words[0].substr(0, 30),
                  "'");
    if (!statement({"outer", "loop"}, 0, nullptr, "'outer loop'"))
      return std::unexpected(status.error());
    std::vector<std::int64_t> polygon;
    polygon.reserve(3);
    for (int corner = 0; corner < 3; ++corner) {
      glm::dvec3 p;
      if (!statement({"vertex"}, 3, &p.x, "'vertex x y z' (a facet has 3)"))
        return std::unexpected(status.error());
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return fail("facet ", mesh.polygons.size(), " corner ", corner, " is (", p.x, ", ", p.y,
                    ", ", p.z, "), expected finite coordinates");
      polygon.push_back(merger.index(p));
    }
    if (!statement({"endloop"}, 0, nullptr, "'endloop' (a facet has 3 vertices)"))
      return std::unexpected(status.error());
    if (!statement({"endfacet"}, 0, nullptr, "'endfacet'")) return std::unexpected(status.error());
    mesh.polygons.push_back(std::move(polygon));
  }
  return mesh;
}

}  // namespace

core::Result<ListedMesh> readStl(const std::filesystem::path& path, const std::string& bytes) {
  const bool solid = bytes.starts_with("solid");
  if (bytes.size() >= kBinaryHeaderBytes) {
    const std::size_t triangles = littleEndianCount(bytes);
    const std::size_t expected = kBinaryHeaderBytes + kBinaryTriangleBytes * triangles;
    if (bytes.size() == expected) return readBinary(path, bytes, triangles);
    if (!solid)
      return core::fail(path.string(), ": binary STL declares ", triangles, " triangles (",
                        expected, " bytes: 84 + 50 per triangle) but the file has ", bytes.size(),
                        " bytes (truncated or not an STL file)");
  } else if (!solid) {
    return core::fail(path.string(), ": ", bytes.size(),
                      " bytes, a binary STL needs at least 84 (header and triangle count) and "
                      "an ASCII STL starts with 'solid'");
  }
  auto ascii = readAscii(path, bytes);
  if (!ascii && bytes.size() >= kBinaryHeaderBytes) {
    // Binary files may start with "solid" too: say why this one was not one.
    const std::size_t triangles = littleEndianCount(bytes);
    return core::fail(ascii.error().message, " (read as ASCII STL since it starts with 'solid'; ",
                      "as a binary STL of ", triangles, " triangles it would be ",
                      kBinaryHeaderBytes + kBinaryTriangleBytes * triangles, " bytes, not ",
                      bytes.size(), ")");
  }
  return ascii;
}

}  // namespace fovea::assets
