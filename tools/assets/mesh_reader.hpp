#pragma once
// Reading PLY, OBJ, OFF and STL files (optionally gzip-compressed, `.ply.gz`)
// into a MeshSoup, through OpenMesh's readers (OFF: fovea's own,
// off_reader.hpp), with checks OpenMesh does not make: the file exists, the element counts its
// header declares were all read, every index names a vertex, every coordinate is finite.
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
