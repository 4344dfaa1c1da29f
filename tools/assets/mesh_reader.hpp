#pragma once
// Reading PLY, OBJ, OFF and STL files (optionally gzip-compressed, `.ply.gz`)
// into a MeshSoup, through fovea's own readers (ply_header/ply_reader,
// obj_reader, off_reader, stl_reader; OpenMesh's hung on fuzzed input and
// accepted broken files). Here: the file's size, gzip, the counts a PLY or OFF
// header declares against fovea's limits and the file's size (before any
// reader allocates), then for every format that every index names a vertex
// and every coordinate is finite. Errors name the file, and the line or byte
// where a reader can say it.
#include <filesystem>
#include <string>

#include "engine/core/result.hpp"
#include "tools/assets/mesh_soup.hpp"

namespace fovea::assets {

core::Result<MeshSoup> readMeshFile(const std::filesystem::path& path);
// The same for a file's bytes already in memory; `path` names the file in
// messages and its extension (.ply, .obj, .off, .stl, optionally .gz) says
// which reader parses them.
core::Result<MeshSoup> readMeshBytes(const std::filesystem::path& path, std::string bytes);

}  // namespace fovea::assets
