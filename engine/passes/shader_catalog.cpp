#include "engine/passes/shader_catalog.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> declaredShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  // Each pass appends its variants here (one line per pass).
  return programs;
}

}  // namespace fovea::passes
