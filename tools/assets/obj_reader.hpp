#pragma once
// fovea's own reader of Wavefront OBJ files, in place of OpenMesh's, whose
// assertions aborted `fovea bake` on a face corner without a vertex index
// (fuzz_mesh finding 6) and which accepted indices no vertex had.
//
// Read: `v x y z [w]` (w, the rational weight, is ignored) and `v x y z r g
// b` (vertex colours, an extension OpenMesh read; ignored); `f` with at
// least 3 corners, each `v`, `v/vt`, `v//vn` or `v/vt/vn`, an index being
// 1-based or negative (relative: -1 is the latest), and naming one defined
// above it. Counted for the corners' checks: `vt`, `vn`. Ignored: `vp`, `l`,
// `p`, groups and smoothing (`o`, `g`, `s`, `mg`), materials and display
// attributes (`mtllib`, `usemtl`, `usemap`, `maplib`, `lod`, `bevel`,
// `c_interp`, `d_interp`, `shadow_obj`, `trace_obj`), `#` comments, blank
// lines. A line ending in `\` continues on the next. Refused by line: any
// other statement (free-form curves and surfaces by name), a malformed
// number or corner, index 0, an index past the vertices (or texture
// coordinates, normals) defined so far, a non-finite position, more than
// 2^25 vertices or faces. Polygons are kept as listed (cleaning
// fan-triangulates them).
#include <filesystem>
#include <string>

#include "engine/core/result.hpp"
#include "tools/assets/listed_mesh.hpp"

namespace fovea::assets {

core::Result<ListedMesh> readObj(const std::filesystem::path& path, const std::string& bytes);

}  // namespace fovea::assets
