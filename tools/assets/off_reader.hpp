#pragma once
// fovea's own reader of ASCII OFF files (Geomview's Object File Format), in
// place of OpenMesh's: that reader looped for seconds or forever on a
// variant keyword it did not know, a comment before the counts, counts on
// the keyword line, or a face whose vertex count was negative or past the
// end of the file (all found by fuzz_mesh), and a header check in front of
// it could not catch the next shape. This one reads exactly the declared
// counts and names the line of anything else.
//
// Accepted: the keyword [ST][C][N]OFF alone or followed by the counts on its
// line; the vertex, face and (ignored) edge counts; one vertex per line (its
// first three numbers are the position; texture coordinates, colours and
// normals after them are ignored); one face per line, "K i1 ... iK" with
// K >= 3 (colours after the indices are ignored); "#" comments to the end of
// any line and blank lines. Refused, by name: 4OFF and nOFF (more than three
// dimensions) and BINARY.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/core/result.hpp"
#include "tools/assets/listed_mesh.hpp"

namespace fovea::assets {

struct OffCounts {
  std::size_t vertices = 0;
  std::size_t faces = 0;
};

// The header alone, to check its counts against fovea's limits before
// anything is allocated.
core::Result<OffCounts> readOffHeader(const std::filesystem::path& path, const std::string& bytes);

// The whole file (indices as listed, checked later), once readOffHeader's
// counts passed the limits.
core::Result<ListedMesh> readOffBody(const std::filesystem::path& path, const std::string& bytes);

}  // namespace fovea::assets
