#pragma once
// The header of a PLY file (Greg Turk's polygon file format), parsed into
// the layout of its body: the encoding, each element with its count and its
// properties' types, and where the body starts. Every line is checked: OpenMesh's reader,
// which fovea used before, looped forever on a header that never ended, an
// element or property line it could not parse, an unknown type or a missing
// format line (fuzz_mesh findings 4, 5, 8, 10, 11).
//
// Accepted: "ply" on the first line; one "format ascii|binary_little_endian|
// binary_big_endian 1.0"; comment and obj_info lines; "element NAME COUNT"
// (each name once, at least one property); "property TYPE NAME" and
// "property list COUNT_TYPE ITEM_TYPE NAME" with PLY's types (char uchar
// short ushort int uint float double and int8 ... float64; a list's count
// type an integer type); "end_header" within the first 64 KiB; an element
// named "vertex". Which properties the vertices and faces need is
// ply_reader's to check, after mesh_reader checked the counts.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/result.hpp"

namespace fovea::assets {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t plySize(PlyType type);
bool plyIsInteger(PlyType type);
const char* plyTypeName(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;  // a list's item type
  bool isList = false;
  PlyType countType = PlyType::UInt8;  // lists only
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t line = 0;  // of its element line, for messages
};

enum class PlyFormat : std::uint8_t { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;  // in file order, the order of the body
  std::size_t bodyOffset = 0;        // the byte after end_header's newline
  std::size_t bodyLine = 0;          // that byte's line number
};

core::Result<PlyHeader> readPlyHeader(const std::filesystem::path& path, const std::string& bytes);

}  // namespace fovea::assets
