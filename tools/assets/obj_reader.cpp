#include "tools/assets/obj_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "tools/assets/text_lines.hpp"

namespace fovea::assets {
namespace {

// Statements that describe no polygon geometry, and so are skipped.
constexpr std::string_view kIgnored[] = {
    "vp",     "l",      "p",   "o",     "g",        "s",        "mg",         "mtllib",   "usemtl",
    "usemap", "maplib", "lod", "bevel", "c_interp", "d_interp", "shadow_obj", "trace_obj"};
// Free-form geometry, which fovea cannot bake into triangles.
constexpr std::string_view kFreeForm[] = {"cstype", "deg",  "bmat",  "step", "curv", "curv2",
                                          "surf",   "parm", "trim",  "hole", "scrv", "sp",
                                          "end",    "con",  "ctech", "stech"};

// The logical lines of an OBJ file: "#" comments cut off, a trailing "\"
// joining the next physical line, blank lines skipped. number() is the line
// a logical line starts on.
class ObjLines {
 public:
  explicit ObjLines(const std::string& bytes) : bytes_(bytes) {}

  bool next(std::vector<std::string_view>& words) {
    words.clear();
    while (words.empty() && at_ < bytes_.size()) {
      joined_.clear();
      number_ = physical_ + 1;
      bool more = true;
      while (more && at_ < bytes_.size()) {
        const std::size_t end = std::min(bytes_.find('\n', at_), bytes_.size());
        std::string_view line = std::string_view(bytes_).substr(at_, end - at_);
        at_ = end + 1;
        ++physical_;
        line = line.substr(0, line.find('#'));
        while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back())))
          line.remove_suffix(1);
        more = !line.empty() && line.back() == '\\';
        if (more) line.remove_suffix(1);
        joined_.append(line);
        joined_.push_back(' ');
      }
      TextLines::split(joined_, words);
    }
    return !words.empty();
  }
  std::size_t number() const { return number_; }

 private:
  const std::string& bytes_;
  std::string joined_;
  std::size_t at_ = 0;
  std::size_t physical_ = 0;
  std::size_t number_ = 0;
};

struct Counts {
  std::size_t vertices = 0, textureCoordinates = 0, normals = 0;
};

template <std::size_t N>
bool among(std::string_view word, const std::string_view (&list)[N]) {
  return std::find(std::begin(list), std::end(list), word) != std::end(list);
}

}  // namespace

core::Result<ListedMesh> readObj(const std::filesystem::path& path, const std::string& bytes) {
  ObjLines lines(bytes);
  std::vector<std::string_view> words;
  const auto fail = [&](const auto&... parts) {
    return core::fail(path.string(), ": line ", lines.number(), ": ", parts...);
  };
  ListedMesh mesh;
  Counts counts;
  while (lines.next(words)) {
    const std::string_view keyword = words[0];
    if (keyword == "v") {
      const std::size_t numbers = words.size() - 1;
      if (numbers != 3 && numbers != 4 && numbers != 6)
        return fail("vertex has ", numbers, " numbers; expected x y z, x y z w or x y z r g b");
      double values[6];
      for (std::size_t k = 0; k < numbers; ++k)
        if (!parseWhole(words[k + 1], values[k]))
          return fail("vertex number ", k + 1, " is '", words[k + 1].substr(0, 30),
                      "', expected a number");
      const glm::dvec3 p(values[0], values[1], values[2]);
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return fail("vertex ", mesh.positions.size() + 1, " is (", p.x, ", ", p.y, ", ", p.z,
                    "), expected finite coordinates");
      if (mesh.positions.size() == kMaxMeshElements)
        return fail("more than ", kMaxMeshElements, " vertices; fovea accepts at most 2^25");
      mesh.positions.push_back(p);
      counts.vertices = mesh.positions.size();
    } else if (keyword == "vt") {
      ++counts.textureCoordinates;
    } else if (keyword == "vn") {
      ++counts.normals;
    } else if (keyword == "f") {
      if (words.size() < 4)
        return fail("face has ", words.size() - 1, " corners, expected at least 3");
      if (mesh.polygons.size() == kMaxMeshElements)
        return fail("more than ", kMaxMeshElements, " faces; fovea accepts at most 2^25");
      std::vector<std::int64_t> polygon;
      polygon.reserve(words.size() - 1);
      for (std::size_t c = 1; c < words.size(); ++c) {
        const std::string_view corner = words[c];
        const auto shape = [&] {
          return fail("face corner '", corner.substr(0, 30),
                      "' is not v, v/vt, v//vn or v/vt/vn (indices, 1-based or negative)");
        };
        std::string_view parts[3];
        std::size_t count = 0, start = 0;
        for (;;) {
          const std::size_t slash = corner.find('/', start);
          if (count == 3) return shape();  // a fourth component
          parts[count++] = corner.substr(start, slash - start);
          if (slash == std::string_view::npos) break;
          start = slash + 1;
        }
        // v/ and v/vt/ leave a component empty that only v//vn may.
        if (parts[0].empty() || (count == 2 && parts[1].empty()) ||
            (count == 3 && parts[2].empty()))
          return shape();
        const char* kinds[] = {"vertex", "texture coordinate", "normal"};
        const char* plurals[] = {"vertices are", "texture coordinates are", "normals are"};
        const std::size_t defined[] = {counts.vertices, counts.textureCoordinates, counts.normals};
        std::int64_t resolved[3] = {0, 0, 0};
        for (std::size_t k = 0; k < count; ++k) {
          if (parts[k].empty()) continue;
          std::int64_t index = 0;
          if (!parseWhole(parts[k], index)) return shape();
          if (index == 0)
            return fail("face corner '", corner.substr(0, 30), "' has ", kinds[k],
                        " index 0; OBJ indices start at 1 (or count back from -1)");
          const auto n = static_cast<std::int64_t>(defined[k]);
          resolved[k] = index > 0 ? index - 1 : n + index;
          if (resolved[k] < 0 || resolved[k] >= n)
            return fail("face corner '", corner.substr(0, 30), "' refers to ", kinds[k], " ", index,
                        ", but ", n, " ", n == 1 ? kinds[k] : plurals[k], n == 1 ? " is" : "",
                        " defined above it");
        }
        polygon.push_back(resolved[0]);
      }
      mesh.polygons.push_back(std::move(polygon));
    } else if (among(keyword, kFreeForm)) {
      return fail("'", keyword, "' is free-form geometry (curves and surfaces), which fovea ",
                  "cannot bake; export polygons");
    } else if (!among(keyword, kIgnored)) {
      return fail("unknown statement '", keyword.substr(0, 30),
                  "'; expected v, vt, vn, f or one OBJ fovea ignores (o, g, s, usemtl, ...)");
    }
  }
  return mesh;
}

}  // namespace fovea::assets
