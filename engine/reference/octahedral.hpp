#pragma once
// The C++ twin of shaders/include/octahedral.glsl: octahedral encoding of unit
// vectors into two numbers in [-1, 1] (view-space normals in the RG16F
// G-buffer). Same maths, line for line, so CPU references decode exactly what
// the shaders decode.
#include <glm/glm.hpp>

namespace fovea::reference {

// Any non-zero vector (need not be unit length). Zero or non-finite input
// encodes as (0, 0), which decodes to +Z.
glm::vec2 octahedralEncode(const glm::vec3& n);
// A unit vector for any input; components outside [-1, 1] are clamped.
glm::vec3 octahedralDecode(const glm::vec2& e);

// The encoding rounded to half precision as an RG16F texture stores it.
glm::vec2 roundToHalf(const glm::vec2& v);

}  // namespace fovea::reference
