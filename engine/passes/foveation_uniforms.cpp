#include "engine/passes/foveation_uniforms.hpp"

namespace fovea::passes {

void setFoveationUniforms(const gpu::Program& program, const foveation::SampleBudget& budget) {
  program.set("foveaCmPerPx", budget.cmPerPx);
  program.set("foveaHalfSizePx", budget.halfSizePx);
  program.set("foveaDistanceCm", budget.distanceCm);
  program.set("foveaGazeCm", budget.gazeCm);
  program.set("foveaMinSamples", budget.minSamples);
  program.set("foveaMaxSamples", budget.maxSamples);
  program.set("foveaScale", static_cast<float>(budget.scale));
  program.set("foveaDisplayLimitCpd", static_cast<float>(budget.displayLimitCpd));
  program.set("foveaTan2Thresholds[0]", std::span<const float>(budget.tan2Thresholds));
}

}  // namespace fovea::passes
