#pragma once
// What every mesh fuzz target (mesh, mesh_ply, mesh_obj, mesh_stl) checks of
// one file's bytes: readMeshBytes either refuses them with a message or
// gives a soup with faces whose every index names a vertex and whose every
// position is finite, which cleanMesh then turns into a mesh whose report
// matches it.
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_check.hpp"
#include "tools/assets/mesh_cleaning.hpp"
#include "tools/assets/mesh_reader.hpp"

namespace fovea::fuzz {

inline int checkMeshBytes(const char* name, std::string_view bytes) {
  auto soup = assets::readMeshBytes(name, std::string(bytes));
  if (!soup) {
    FUZZ_CHECK(!soup.error().message.empty());
    return 0;
  }
  FUZZ_CHECK(!soup->positions.empty() && !soup->polygons.empty());
  for (const auto& p : soup->positions)
    FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
  for (const auto& polygon : soup->polygons) {
    FUZZ_CHECK(polygon.size() >= 3);
    for (std::uint32_t index : polygon) FUZZ_CHECK(index < soup->positions.size());
  }
  auto cleaned = assets::cleanMesh(*soup, name);
  if (!cleaned) return 0;
  FUZZ_CHECK(cleaned->report.outputTriangles == cleaned->mesh.n_faces());
  FUZZ_CHECK(cleaned->report.outputVertices == cleaned->mesh.n_vertices());
  return 0;
}

}  // namespace fovea::fuzz
