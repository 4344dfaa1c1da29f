#include "tools/assets/off_reader.hpp"

#include <limits>
#include <string_view>

#include "tools/assets/text_lines.hpp"

namespace fovea::assets {
namespace {

// The lines of an OFF file as words, "#" comments cut off, blank lines skipped.
class OffLines : public TextLines {
 public:
  explicit OffLines(const std::string& bytes) : TextLines(bytes, '#') {}
};

core::Result<OffCounts> parseHeader(const std::filesystem::path& path, OffLines& lines) {
  std::vector<std::string_view> words;
  if (!lines.next(words)) return core::fail(path.string(), ": file holds no OFF keyword");
  const std::string_view keyword = words[0];
  std::string_view rest = keyword;
  const auto take = [&](std::string_view prefix) {
    if (!rest.starts_with(prefix)) return false;
    rest.remove_prefix(prefix.size());
    return true;
  };
  take("ST");
  take("C");
  take("N");
  const bool fourDimensions = take("4");
  const bool extraDimensions = take("n") || fourDimensions;
  if (rest != "OFF")
    return core::fail(path.string(), ": line ", lines.number(), ": '", keyword.substr(0, 30),
                      "' is not an OFF keyword ([ST][C][N]OFF), not an OFF file");
  if (extraDimensions)
    return core::fail(path.string(), ": '", keyword,
                      "' declares vertices of more than 3 dimensions, which fovea cannot bake");
  words.erase(words.begin());
  if (!words.empty() && words[0] == "BINARY")
    return core::fail(path.string(),
                      ": binary OFF is not supported; convert it to ASCII OFF or PLY");
  if (words.empty() && !lines.next(words))
    return core::fail(path.string(), ": OFF header ends before its vertex and face counts");

  // A count beyond 64 bits reads as the largest, which the limits refuse.
  OffCounts counts;
  std::size_t* targets[] = {&counts.vertices, &counts.faces};
  for (std::size_t k = 0; k < words.size(); ++k) {
    std::size_t value = 0;
    const bool digits = words[k].find_first_not_of("0123456789") == std::string_view::npos;
    if (!digits || words.size() > 3)
      return core::fail(path.string(), ": line ", lines.number(),
                        ": expected the vertex, face and edge counts (2 or 3 whole numbers), "
                        "found '",
                        words[k].substr(0, 30), "'");
    if (!parseWhole(words[k], value)) value = std::numeric_limits<std::size_t>::max();
    if (k < 2) *targets[k] = value;
  }
  if (words.size() < 2)
    return core::fail(path.string(), ": line ", lines.number(),
                      ": expected the vertex and face counts, found only one number");
  return counts;
}

}  // namespace

core::Result<OffCounts> readOffHeader(const std::filesystem::path& path, const std::string& bytes) {
  OffLines lines(bytes);
  return parseHeader(path, lines);
}

core::Result<ListedMesh> readOffBody(const std::filesystem::path& path, const std::string& bytes) {
  OffLines lines(bytes);
  auto counts = parseHeader(path, lines);
  if (!counts) return std::unexpected(counts.error());
  // Nothing is reserved from the counts: the vectors grow with what the
  // file really holds.
  ListedMesh mesh;
  std::vector<std::string_view> words;
  const auto ended = [&](const char* what, std::size_t read, std::size_t declared) {
    return core::fail(path.string(), ": file ends after ", read, " of its ", declared, " ", what,
                      " (truncated)");
  };
  for (std::size_t v = 0; v < counts->vertices; ++v) {
    if (!lines.next(words)) return ended("vertices", v, counts->vertices);
    glm::dvec3 p;
    for (int axis = 0; axis < 3; ++axis)
      if (axis >= static_cast<int>(words.size()) ||
          !parseWhole(words[static_cast<std::size_t>(axis)], p[axis]))
        return core::fail(path.string(), ": line ", lines.number(), ": vertex ", v,
                          " needs three numbers x y z first");
    mesh.positions.push_back(p);
  }
  for (std::size_t f = 0; f < counts->faces; ++f) {
    if (!lines.next(words)) return ended("faces", f, counts->faces);
    std::size_t corners = 0;
    if (!parseWhole(words[0], corners) || corners < 3 || corners > words.size() - 1)
      return core::fail(path.string(), ": line ", lines.number(), ": face ", f, " starts with '",
                        words[0].substr(0, 30), "'; expected its vertex count K >= 3, then K ",
                        "indices (the line has ", words.size() - 1, " more words)");
    std::vector<std::int64_t> polygon(corners);
    for (std::size_t c = 0; c < corners; ++c)
      if (!parseWhole(words[c + 1], polygon[c]))
        return core::fail(path.string(), ": line ", lines.number(), ": face ", f, " corner ", c,
                          " is '", words[c + 1].substr(0, 30), "', expected a vertex index");
    mesh.polygons.push_back(std::move(polygon));
  }
  if (lines.next(words))
    return core::fail(path.string(), ": line ", lines.number(), ": more records than the ",
                      counts->vertices, " vertices and ", counts->faces,
                      " faces the header declares");
  return mesh;
}

}  // namespace fovea::assets
