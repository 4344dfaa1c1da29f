#pragma once
// Hands a frame's foveation::SampleBudget to a program that includes
// shaders/include/foveation.glsl.
#include "engine/foveation/sample_budget.hpp"
#include "engine/gpu/program.hpp"

namespace fovea::passes {

void setFoveationUniforms(const gpu::Program& program, const foveation::SampleBudget& budget);

}  // namespace fovea::passes
