#pragma once
// Every shader program variant the engine's passes can ask for. `fovea
// shaders` emits them all and a ctest test validates each with
// glslangValidator; at run time a pass compiles only the variants the scene
// uses (gpu::ShaderLibrary caches by variant key).
#include <vector>

#include "engine/gpu/shader_source.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> declaredShaderPrograms();

}  // namespace fovea::passes
