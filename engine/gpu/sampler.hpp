#pragma once
// Sampler objects: how a pass filters and wraps the textures it reads.
#include <string>

#include "engine/gpu/handle.hpp"

namespace fovea::gpu {

struct SamplerDesc {
  GLenum minFilter = GL_NEAREST;
  GLenum magFilter = GL_NEAREST;
  GLenum wrap = GL_CLAMP_TO_EDGE;
};

class Sampler {
 public:
  Sampler(const std::string& label, const SamplerDesc& desc);
  GLuint id() const { return handle_.get(); }
  void bind(GLuint unit) const { glBindSampler(unit, id()); }

 private:
  static void destroy(GLuint name) { glDeleteSamplers(1, &name); }
  using Handle = GlHandle<GlObjectKind::sampler, destroy>;
  Handle handle_;
};

}  // namespace fovea::gpu
