#pragma once
// Decimation with OpenMesh's Decimater: quadric error (Garland-Heckbert) picks
// the collapse order, a normal-deviation guard refuses collapses that would
// turn a face by more than a limit (no folded-over or flipped faces).
#include <cstddef>

#include "tools/assets/openmesh_types.hpp"

namespace fovea::assets {

struct DecimationResult {
  std::size_t trianglesBefore = 0;
  std::size_t trianglesAfter = 0;  // above the target when the guard stopped it
};

// Collapses edges until the mesh has at most targetTriangles triangles or no
// collapse passes the guard. A target at or above the count leaves the mesh as
// it is.
DecimationResult decimateToTriangles(TriMesh& mesh, std::size_t targetTriangles,
                                     double maxNormalDeviationDeg);

}  // namespace fovea::assets
