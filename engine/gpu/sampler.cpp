#include "engine/gpu/sampler.hpp"

#include "engine/gpu/debug.hpp"

namespace fovea::gpu {

Sampler::Sampler(const std::string& label, const SamplerDesc& desc) {
  GLuint name = 0;
  glCreateSamplers(1, &name);
  handle_ = Handle(name);
  glSamplerParameteri(name, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(desc.minFilter));
  glSamplerParameteri(name, GL_TEXTURE_MAG_FILTER, static_cast<GLint>(desc.magFilter));
  glSamplerParameteri(name, GL_TEXTURE_WRAP_S, static_cast<GLint>(desc.wrap));
  glSamplerParameteri(name, GL_TEXTURE_WRAP_T, static_cast<GLint>(desc.wrap));
  labelObject(GL_SAMPLER, name, label);
}

}  // namespace fovea::gpu
