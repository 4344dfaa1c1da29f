#include "tools/assets/ply_header.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>
#include <string_view>

#include "tools/assets/text_lines.hpp"

namespace fovea::assets {
namespace {

struct TypeName {
  const char* name;
  PlyType type;
};
constexpr TypeName kTypeNames[] = {
    {"char", PlyType::Int8},      {"uchar", PlyType::UInt8},    {"short", PlyType::Int16},
    {"ushort", PlyType::UInt16},  {"int", PlyType::Int32},      {"uint", PlyType::UInt32},
    {"float", PlyType::Float32},  {"double", PlyType::Float64}, {"int8", PlyType::Int8},
    {"uint8", PlyType::UInt8},    {"int16", PlyType::Int16},    {"uint16", PlyType::UInt16},
    {"int32", PlyType::Int32},    {"uint32", PlyType::UInt32},  {"float32", PlyType::Float32},
    {"float64", PlyType::Float64}};

std::optional<PlyType> parseType(std::string_view word) {
  for (const auto& known : kTypeNames)
    if (word == known.name) return known.type;
  return std::nullopt;
}

}  // namespace

std::size_t plySize(PlyType type) {
  switch (type) {
    case PlyType::Int8:
    case PlyType::UInt8: return 1;
    case PlyType::Int16:
    case PlyType::UInt16: return 2;
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

bool plyIsInteger(PlyType type) { return type != PlyType::Float32 && type != PlyType::Float64; }

const char* plyTypeName(PlyType type) {
  for (const auto& known : kTypeNames)
    if (known.type == type) return known.name;
  return "?";
}

core::Result<PlyHeader> readPlyHeader(const std::filesystem::path& path, const std::string& bytes) {
  // A header longer than this is not one: without the limit, a file with no
  // end_header would be scanned to its end line by line for nothing.
  constexpr std::size_t kHeaderLimit = 64 * 1024;
  const std::string_view text(bytes.data(), std::min(bytes.size(), kHeaderLimit));
  PlyHeader header;
  bool sawFormat = false;
  std::size_t at = 0;
  for (std::size_t number = 1; at < text.size(); ++number) {
    const std::size_t newline = text.find('\n', at);
    if (newline == std::string_view::npos && text.size() < bytes.size()) break;  // past the limit
    const std::size_t end = newline == std::string_view::npos ? text.size() : newline;
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto fail = [&](const char* expected) {
      return core::fail(path.string(), ": PLY header line ", number, ": expected ", expected,
                        ", found \"", line.substr(0, 60), "\"");
    };
    if (!std::all_of(line.begin(), line.end(),
                     [](unsigned char c) { return std::isprint(c) || c == '\t'; }))
      return fail("printable text");
    std::vector<std::string_view> words;
    TextLines::split(line, words);
    const std::string_view keyword = words.empty() ? std::string_view() : words[0];
    if (number == 1) {
      if (keyword != "ply" || words.size() != 1) return fail("\"ply\" alone on the first line");
      continue;
    }
    if (keyword == "end_header") {
      if (!sawFormat) return fail("a format line before end_header");
      const bool hasVertices = std::any_of(header.elements.begin(), header.elements.end(),
                                           [](const PlyElement& e) { return e.name == "vertex"; });
      if (!hasVertices) return fail("an element vertex line before end_header");
      if (header.elements.back().properties.empty())
        return fail("a property line for the last element before end_header");
      header.bodyOffset = std::min(at, bytes.size());
      header.bodyLine = number + 1;
      return header;
    }
    if (keyword == "format") {
      if (sawFormat || words.size() != 3 || words[2] != "1.0")
        return fail("one \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (words[1] == "ascii")
        header.format = PlyFormat::Ascii;
      else if (words[1] == "binary_little_endian")
        header.format = PlyFormat::BinaryLittleEndian;
      else if (words[1] == "binary_big_endian")
        header.format = PlyFormat::BinaryBigEndian;
      else
        return fail("one \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      sawFormat = true;
    } else if (keyword == "element") {
      if (words.size() != 3 || words[2].find_first_not_of("0123456789") != std::string_view::npos)
        return fail("element NAME COUNT");
      const std::string_view name = words[1];
      if (std::any_of(header.elements.begin(), header.elements.end(),
                      [&](const PlyElement& e) { return e.name == name; }))
        return fail("each element once");
      // A record of no bytes would make a count of 2^25 cost nothing to
      // declare and a loop to skip.
      if (!header.elements.empty() && header.elements.back().properties.empty())
        return fail("a property line for the element before (an element without properties)");
      // A count that does not fit 64 bits reads as the largest, which the
      // plausibility check of mesh_reader then refuses by its size.
      PlyElement element{std::string(name), std::numeric_limits<std::size_t>::max(), {}, number};
      parseWhole(words[2], element.count);
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      const bool isList = words.size() > 1 && words[1] == "list";
      const std::size_t first = isList ? 2 : 1, types = isList ? 2 : 1;
      std::optional<PlyType> type, countType;
      if (!header.elements.empty() && words.size() == first + types + 1) {
        type = parseType(words[first + types - 1]);
        countType = isList ? parseType(words[first]) : PlyType::UInt8;
      }
      if (!type || !countType)
        return fail(
            "after an element line, \"property TYPE NAME\" or \"property list "
            "COUNT_TYPE ITEM_TYPE NAME\" with PLY's types (char, uchar, short, ushort, "
            "int, uint, float, double, int8 ... float64)");
      if (!plyIsInteger(*countType)) return fail("a list whose count type is an integer type");
      auto& properties = header.elements.back().properties;
      const std::string_view name = words.back();
      if (std::any_of(properties.begin(), properties.end(),
                      [&](const PlyProperty& p) { return p.name == name; }))
        return fail("each property of an element once");
      properties.push_back({std::string(name), *type, isList, *countType});
    } else if (keyword != "comment" && keyword != "obj_info") {
      return fail("ply, format, comment, obj_info, element, property or end_header");
    }
  }
  return core::fail(path.string(), ": PLY header has no end_header line in its first ",
                    kHeaderLimit, " bytes (truncated or not a PLY file)");
}

}  // namespace fovea::assets
