#include "engine/passes/ao_frame_reduction.hpp"

#include <algorithm>

namespace fovea::passes {

core::Result<void> checkAoFrameReduction(const AoFrameReduction& r, std::string_view pass) {
  if (!r.historyCount.valid() || r.historyCap < 1 || r.divisor < 1)
    return core::fail(pass, " frame reduction: history count ",
                      r.historyCount.valid() ? "given" : "missing", ", cap ", r.historyCap,
                      ", divisor ", r.divisor, "; expected a texture, cap >= 1, divisor >= 1");
  return {};
}

gpu::ShaderProgramDesc withAoFrameReduction(gpu::ShaderProgramDesc program) {
  program.name += "_frame_reduction";
  program.defines.push_back({"FRAME_SAMPLES", "1"});
  return program;
}

void setAoFrameReductionUniforms(const gpu::Program& p, const AoFrameReduction& r) {
  p.set("historyCap", static_cast<float>(r.historyCap));
  p.set("frameSampleDivisor", static_cast<float>(r.divisor));
  const int fullQuality = r.fullQualitySamples;
  p.set("fullQualitySamples",
        static_cast<float>(fullQuality > 0 ? std::min(fullQuality, r.historyCap) : r.historyCap));
}

}  // namespace fovea::passes
