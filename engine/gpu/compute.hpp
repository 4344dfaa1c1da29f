#pragma once
// Compute dispatch over a 2-D image, the one place compute passes cover an
// image with work groups and publish their writes.
#include <glm/glm.hpp>

#include "engine/gpu/gl.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::gpu {

// Binds level 0 of `texture` as image `unit` (the GLSL `binding`), with the
// texture's own format, for imageStore (write) or imageLoad (read).
enum class ImageAccess { read, write, readWrite };
void bindImage(GLuint unit, const Texture2D& texture, ImageAccess access);

// Dispatches ceil(size / groupSize) work groups (the shader skips
// invocations outside `size`), then a barrier so that later texture fetches,
// image loads and SSBO reads see what this dispatch wrote.
void dispatchCovering(glm::ivec2 size, glm::ivec2 groupSize);

}  // namespace fovea::gpu
