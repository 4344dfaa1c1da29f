#pragma once
// fovea's own reader of STL files (binary and ASCII), in place of
// OpenMesh's, with every record checked and errors by byte (binary) or line
// (ASCII).
//
// Which encoding: a file of exactly 84 + 50·N bytes, where N is the 32-bit
// little-endian count at byte 80, is binary, even when its 80-byte header
// starts with "solid" (several exporters write that); any other file must
// be ASCII and start with "solid". Binary: per triangle a normal (ignored),
// three vertices of three floats and a 16-bit attribute count (ignored).
// ASCII: `solid [name]`, then facets `facet normal i j k` / `outer loop` /
// three `vertex x y z` / `endloop` / `endfacet`, then `endsolid [name]`, one
// statement a line; several solids may follow one another, nothing else.
//
// STL lists each triangle's corners by value; corners with equal
// coordinates become one vertex (as OpenMesh's reader did), so that
// cleaning and decimation see a connected surface.
#include <filesystem>
#include <string>

#include "engine/core/result.hpp"
#include "tools/assets/listed_mesh.hpp"

namespace fovea::assets {

core::Result<ListedMesh> readStl(const std::filesystem::path& path, const std::string& bytes);

}  // namespace fovea::assets
