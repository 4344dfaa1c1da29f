#include "engine/gpu/compute.hpp"

#include "engine/gpu/format.hpp"

namespace fovea::gpu {

void bindImage(GLuint unit, const Texture2D& texture, ImageAccess access) {
  const GLenum glAccess = access == ImageAccess::read    ? GL_READ_ONLY
                          : access == ImageAccess::write ? GL_WRITE_ONLY
                                                         : GL_READ_WRITE;
  glBindImageTexture(unit, texture.id(), 0, GL_FALSE, 0, glAccess,
                     formatInfo(texture.format()).internalFormat);
}

void dispatchCovering(glm::ivec2 size, glm::ivec2 groupSize) {
  const glm::ivec2 groups = (size + groupSize - 1) / groupSize;
  glDispatchCompute(static_cast<GLuint>(groups.x), static_cast<GLuint>(groups.y), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                  GL_SHADER_STORAGE_BARRIER_BIT);
}

}  // namespace fovea::gpu
