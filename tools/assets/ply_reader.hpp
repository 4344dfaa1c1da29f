#pragma once
// fovea's own reader of a PLY file's body (ASCII, binary little- and
// big-endian), given its header (ply_header.hpp), in place of OpenMesh's:
// that reader hung on fuzzed headers and accepted a face line that declared
// 255 indices and gave 3. This one reads exactly the declared elements in
// their declared order and types, and names the line (ASCII) or byte
// (binary) of anything else.
//
// Needed: the element "vertex" with scalar properties x, y and z (any
// numeric type); the element "face", if present, with a list
// "vertex_indices" (or "vertex_index") of integers, each face at least 3
// indices. Every other property and element, lists included, is read by its
// declared types and dropped. ASCII: one record per line, exactly the words
// its properties take (blank lines are skipped). Binary: nothing after the
// last record. Refused: non-finite positions, a vertex index outside the
// vertices (when the vertices come first, else mesh_reader's final check),
// a count the remaining bytes cannot hold, checked before anything is
// reserved for it.
#include <filesystem>
#include <string>

#include "engine/core/result.hpp"
#include "tools/assets/listed_mesh.hpp"
#include "tools/assets/ply_header.hpp"

namespace fovea::assets {

// `header` is readPlyHeader's of the same bytes, its counts already checked
// against fovea's limits.
core::Result<ListedMesh> readPlyBody(const std::filesystem::path& path, const std::string& bytes,
                                     const PlyHeader& header);

}  // namespace fovea::assets
