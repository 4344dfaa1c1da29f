#include "engine/passes/shader_catalog.hpp"

#include "engine/passes/ao_temporal.hpp"
#include "engine/passes/deferred_frame.hpp"
#include "engine/passes/demo_frame.hpp"
#include "engine/passes/foveation_views.hpp"
#include "engine/passes/gd_ssao.hpp"
#include "engine/passes/gtao.hpp"
#include "engine/passes/host_gbuffer.hpp"
#include "engine/passes/multirate_ao.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> declaredShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  // Each pass appends its variants here (one line per pass).
  auto append = [&](const std::vector<gpu::ShaderProgramDesc>& more) {
    programs.insert(programs.end(), more.begin(), more.end());
  };
  append(demoFrameShaderPrograms());
  append(ssaoShaderPrograms());         // the AO input, ssao and its bilateral blur
  append(gtaoShaderPrograms());         // the horizon-based estimator, per rate and reduced
  append(multiRateAoShaderPrograms());  // SSAO and blur per rate, the upsampling
  append({aoTemporalProgram(false), aoTemporalProgram(true), aoTemporalProgram(false, true),
          aoTemporalProgram(true, true), aoReprojectProgram(false), aoReprojectProgram(true),
          ssaoFrameReductionProgram(1), ssaoFrameReductionProgram(2),
          ssaoFrameReductionProgram(4)});  // temporal accumulation
  append(deferredShaderPrograms());  // gbuffer (by targets), lighting, light culling, composite
  append(foveationViewShaderPrograms());
  append(hostGBufferShaderPrograms());
  // The render-graph gpu tests' pattern passes (tests/gpu/graph).
  append({gpu::fullscreenProgram("test_fill", "test/fill_pattern.frag"),
          gpu::fullscreenProgram("test_combine", "test/combine_pattern.frag", {{"SCALE", "3u"}}),
          {.name = "test_buffer_combine", .computePath = "test/buffer_combine.comp"}});
  return programs;
}

}  // namespace fovea::passes
