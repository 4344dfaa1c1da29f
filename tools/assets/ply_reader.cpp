#include "tools/assets/ply_reader.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "tools/assets/text_lines.hpp"

namespace fovea::assets {
namespace {

// Where the positions and the index lists are among the declared properties.
struct Layout {
  std::size_t vertexElement = 0;
  std::size_t xyz[3] = {0, 0, 0};
  std::optional<std::size_t> faceElement;
  std::size_t faceIndices = 0;
};

core::Result<Layout> locate(const std::filesystem::path& path, const PlyHeader& header) {
  Layout layout;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    const auto find = [&](std::string_view name) -> std::optional<std::size_t> {
      for (std::size_t p = 0; p < element.properties.size(); ++p)
        if (element.properties[p].name == name) return p;
      return std::nullopt;
    };
    if (element.name == "vertex") {
      layout.vertexElement = e;
      const char* axes[] = {"x", "y", "z"};
      for (int axis = 0; axis < 3; ++axis) {
        const auto p = find(axes[axis]);
        if (!p || element.properties[*p].isList)
          return core::fail(path.string(), ": PLY header line ", element.line,
                            ": element vertex has no scalar property '", axes[axis],
                            "'; expected x, y and z");
        layout.xyz[axis] = *p;
      }
    } else if (element.name == "face") {
      auto p = find("vertex_indices");
      if (!p) p = find("vertex_index");
      if (!p || !element.properties[*p].isList || !plyIsInteger(element.properties[*p].type))
        return core::fail(path.string(), ": PLY header line ", element.line,
                          ": element face has no list of integers named vertex_indices or "
                          "vertex_index");
      layout.faceElement = e;
      layout.faceIndices = *p;
    }
  }
  return layout;
}

enum class Got { Value, Missing, Malformed };

// Every PLY type's values, integers included, are exact in a double.
bool inRange(PlyType type, std::int64_t v) {
  switch (type) {
    case PlyType::Int8: return v >= INT8_MIN && v <= INT8_MAX;
    case PlyType::UInt8: return v >= 0 && v <= UINT8_MAX;
    case PlyType::Int16: return v >= INT16_MIN && v <= INT16_MAX;
    case PlyType::UInt16: return v >= 0 && v <= UINT16_MAX;
    case PlyType::Int32: return v >= INT32_MIN && v <= INT32_MAX;
    case PlyType::UInt32: return v >= 0 && v <= UINT32_MAX;
    default: return true;
  }
}

// The records of an ASCII body: one line each.
class AsciiSource {
 public:
  static constexpr bool kText = true;
  AsciiSource(const std::string& bytes, const PlyHeader& header)
      : lines_(std::string_view(bytes).substr(header.bodyOffset), '\0', header.bodyLine) {}

  bool beginRecord() {
    next_ = 0;
    return lines_.next(words_);
  }
  Got value(PlyType type, double& out) {
    if (next_ >= words_.size()) return Got::Missing;
    last_ = words_[next_++];
    if (plyIsInteger(type)) {
      std::int64_t v = 0;
      if (!parseWhole(last_, v) || !inRange(type, v)) return Got::Malformed;
      out = static_cast<double>(v);
      return Got::Value;
    }
    if (!parseWhole(last_, out)) return Got::Malformed;
    if (type == PlyType::Float32 && std::isfinite(out)) {
      // A float property holds what a float holds (as OpenMesh read it);
      // a larger number is not one, and converting it is undefined.
      if (std::abs(out) > std::numeric_limits<float>::max()) return Got::Malformed;
      out = static_cast<float>(out);
    }
    return Got::Value;
  }
  bool canHold(std::uint64_t count, PlyType) const { return count <= words_.size() - next_; }
  std::string holds(PlyType) const {
    return core::concat("the line holds ", words_.size() - next_, " more words");
  }
  bool endRecord() const { return next_ == words_.size(); }
  std::string_view lastWord() const { return last_; }
  std::string where() const { return core::concat("line ", lines_.number()); }
  std::optional<std::string> extra() {
    std::vector<std::string_view> words;
    if (!lines_.next(words)) return std::nullopt;
    return "a record after the last one the header declares";
  }

 private:
  TextLines lines_;
  std::vector<std::string_view> words_;
  std::size_t next_ = 0;
  std::string_view last_;
};

// The records of a binary body, each value bounds-checked as it is read.
class BinarySource {
 public:
  static constexpr bool kText = false;
  BinarySource(const std::string& bytes, const PlyHeader& header)
      : bytes_(bytes),
        at_(header.bodyOffset),
        swap_((header.format == PlyFormat::BinaryBigEndian) !=
              (std::endian::native == std::endian::big)) {}

  bool beginRecord() {
    valueAt_ = at_;
    return at_ < bytes_.size();
  }
  Got value(PlyType type, double& out) {
    valueAt_ = at_;
    const std::size_t size = plySize(type);
    if (bytes_.size() - at_ < size) return Got::Missing;
    unsigned char raw[8];
    std::memcpy(raw, bytes_.data() + at_, size);
    at_ += size;
    if (swap_) std::reverse(raw, raw + size);
    out = decode(type, raw);
    return Got::Value;
  }
  bool canHold(std::uint64_t count, PlyType type) const {
    return count <= (bytes_.size() - at_) / plySize(type);
  }
  std::string holds(PlyType) const {
    return core::concat("only ", bytes_.size() - at_, " bytes remain (truncated)");
  }
  bool endRecord() const { return true; }
  std::string_view lastWord() const { return {}; }
  std::string where() const { return core::concat("byte ", valueAt_); }
  std::optional<std::string> extra() {
    valueAt_ = at_;
    if (at_ == bytes_.size()) return std::nullopt;
    return core::concat(bytes_.size() - at_, " bytes after the last record the header declares");
  }
  std::size_t remaining() const { return bytes_.size() - at_; }

 private:
  template <typename T>
  static double as(const unsigned char* raw) {
    T v;
    std::memcpy(&v, raw, sizeof(T));
    return static_cast<double>(v);
  }
  static double decode(PlyType type, const unsigned char* raw) {
    switch (type) {
      case PlyType::Int8: return as<std::int8_t>(raw);
      case PlyType::UInt8: return as<std::uint8_t>(raw);
      case PlyType::Int16: return as<std::int16_t>(raw);
      case PlyType::UInt16: return as<std::uint16_t>(raw);
      case PlyType::Int32: return as<std::int32_t>(raw);
      case PlyType::UInt32: return as<std::uint32_t>(raw);
      case PlyType::Float32: return as<float>(raw);
      case PlyType::Float64: return as<double>(raw);
    }
    return 0;
  }

  const std::string& bytes_;
  std::size_t at_;
  std::size_t valueAt_ = 0;
  bool swap_;
};

// The fewest bytes one binary record of `element` takes (its lists empty).
std::size_t minimumRecordBytes(const PlyElement& element) {
  std::size_t bytes = 0;
  for (const auto& p : element.properties) bytes += plySize(p.isList ? p.countType : p.type);
  return bytes;
}

// Before anything is reserved: every declared record must fit the body.
core::Result<void> checkBinaryCounts(const std::filesystem::path& path, const PlyHeader& header,
                                     std::size_t bodyBytes) {
  std::size_t left = bodyBytes;
  for (const auto& element : header.elements) {
    // Never 0: readPlyHeader gives every element a property of 1 byte or more.
    const std::size_t each = std::max<std::size_t>(1, minimumRecordBytes(element));
    if (element.count > left / each)
      return core::fail(path.string(), ": PLY header line ", element.line, ": element ",
                        element.name, " declares ", element.count, " records of at least ", each,
                        " bytes, more than the ", left,
                        " bytes of the body left for it hold (truncated or a wrong count)");
    left -= element.count * each;
  }
  return {};
}

std::string plural(const PlyElement& element) {
  if (element.name == "vertex") return "vertices";
  if (element.name == "face") return "faces";
  return "records of element " + element.name;
}

template <class Source>
core::Result<ListedMesh> readRecords(const std::filesystem::path& path, const PlyHeader& header,
                                     const Layout& layout, Source& source, std::size_t bodyBytes) {
  const auto at = [&](const auto&... parts) {
    return core::fail(path.string(), ": ", source.where(), ": ", parts...);
  };
  ListedMesh mesh;
  // Bounded by the body's size, whatever the counts say: twice the body for
  // the positions, about one 16th of it in polygon headers.
  mesh.positions.reserve(std::min(header.elements[layout.vertexElement].count, bodyBytes / 12));
  if (layout.faceElement)
    mesh.polygons.reserve(std::min(header.elements[*layout.faceElement].count, bodyBytes / 16));
  bool verticesRead = false;
  std::vector<std::int64_t> polygon;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    const bool isVertex = e == layout.vertexElement;
    const bool isFace = layout.faceElement && e == *layout.faceElement;
    const std::string noun = isVertex ? "vertex"
                             : isFace ? "face"
                                      : "element " + element.name + " record";
    for (std::size_t r = 0; r < element.count; ++r) {
      if (!source.beginRecord())
        return core::fail(path.string(), ": file ends after ", r, " of its ", element.count, " ",
                          plural(element), " (truncated)");
      const std::string recordAt = source.where();
      glm::dvec3 position(0.0);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        const auto refuse = [&](Got got, PlyType type) {
          if (got == Got::Missing)
            return Source::kText ? at(noun, " ", r, " ends before its property ", property.name)
                                 : at("the file ends inside ", noun, " ", r, "'s property ",
                                      property.name, " (truncated)");
          return at(noun, " ", r, " property ", property.name, " is '",
                    source.lastWord().substr(0, 30), "', expected a value of type ",
                    plyTypeName(type));
        };
        double value = 0;
        if (!property.isList) {
          if (const Got got = source.value(property.type, value); got != Got::Value)
            return refuse(got, property.type);
          for (int axis = 0; axis < 3; ++axis)
            if (isVertex && p == layout.xyz[axis]) position[axis] = value;
          continue;
        }
        if (const Got got = source.value(property.countType, value); got != Got::Value)
          return refuse(got, property.countType);
        const bool indices = isFace && p == layout.faceIndices;
        if (value < 0 || (indices && value < 3))
          return at(noun, " ", r, " list ", property.name, " has a count of ", value,
                    indices ? ", expected at least 3 vertex indices" : ", expected 0 or more");
        const auto count = static_cast<std::uint64_t>(value);
        if (!source.canHold(count, property.type))
          return at(noun, " ", r, " declares ", count,
                    indices ? " vertex indices" : " items in its list " + property.name, " but ",
                    source.holds(property.type));
        polygon.clear();
        for (std::uint64_t k = 0; k < count; ++k) {
          if (const Got got = source.value(property.type, value); got != Got::Value)
            return refuse(got, property.type);
          if (!indices) continue;
          const auto index = static_cast<std::int64_t>(value);
          if (verticesRead && (index < 0 || index >= std::ssize(mesh.positions)))
            return core::fail(path.string(), ": face ", r, " refers to vertex ", index, " (",
                              source.where(), "), expected an index below the vertex count ",
                              mesh.positions.size());
          polygon.push_back(index);
        }
        if (indices) mesh.polygons.push_back(polygon);
      }
      if (!source.endRecord())
        return at(noun, " ", r, " has more words than its ", element.properties.size(),
                  " properties take");
      if (isVertex) {
        if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(position.z))
          return core::fail(path.string(), ": vertex ", r, " (", recordAt, ") is (", position.x,
                            ", ", position.y, ", ", position.z, "), expected finite coordinates");
        mesh.positions.push_back(position);
      }
    }
    if (isVertex) verticesRead = true;
  }
  if (const auto extra = source.extra()) return at(*extra);
  return mesh;
}

}  // namespace

core::Result<ListedMesh> readPlyBody(const std::filesystem::path& path, const std::string& bytes,
                                     const PlyHeader& header) {
  auto layout = locate(path, header);
  if (!layout) return std::unexpected(layout.error());
  const std::size_t bodyBytes = bytes.size() - std::min(header.bodyOffset, bytes.size());
  if (header.format == PlyFormat::Ascii) {
    AsciiSource source(bytes, header);
    return readRecords(path, header, *layout, source, bodyBytes);
  }
  if (auto ok = checkBinaryCounts(path, header, bodyBytes); !ok) return std::unexpected(ok.error());
  BinarySource source(bytes, header);
  return readRecords(path, header, *layout, source, bodyBytes);
}

}  // namespace fovea::assets
