#include "engine/passes/composite_frame.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> deferredShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs = gbufferShaderPrograms();
  for (auto& more : {lightingShaderPrograms(), compositeShaderPrograms()})
    programs.insert(programs.end(), more.begin(), more.end());
  return programs;
}

core::Result<DeferredFrameOutputs> addDeferredFrame(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GBufferInputs& inputs,
                                                    const SceneLights& lights,
                                                    const DeferredFrameSettings& settings) {
  DeferredFrameOutputs out;
  auto gbuffer = addGBufferPass(graph, shaders, inputs, settings.gbuffer);
  if (!gbuffer) return std::unexpected(gbuffer.error());
  out.gbuffer = *gbuffer;

  const FrameGaze& gaze = settings.gaze;
  auto ao = addGdSsaoPass(
      graph, shaders,
      {out.gbuffer.depth, out.gbuffer.normals, inputs.projection, gaze.gazePx, gaze.display,
       gaze.scaleMultiplier, gaze.foveateAtScreenCentre, gaze.forceFullQuality},
      settings.ao);
  if (!ao) return std::unexpected(ao.error());
  out.aoRaw = ao->aoRaw;
  out.ao = ao->ao;
  out.samples = ao->samples;
  out.effectiveAo = ao->effectiveMode;
  out.budget = ao->budget;

  LightingInputs lighting{out.gbuffer.depth,
                          out.gbuffer.normals,
                          out.gbuffer.albedo,
                          out.gbuffer.specular,
                          out.ao,
                          inputs.projection,
                          lights};
  auto lit = addLightingPass(graph, shaders, lighting, settings.lighting);
  if (!lit) return std::unexpected(lit.error());
  out.lit = lit->lit;

  CompositeInputs composite{out.lit,
                            out.ao,
                            out.aoRaw,
                            out.gbuffer.normals,
                            out.gbuffer.depth,
                            out.gbuffer.albedo,
                            inputs.projection[3][2]};
  auto display = addCompositePass(graph, shaders, composite, settings.composite);
  if (!display) return std::unexpected(display.error());
  out.display = display->display;
  return out;
}

}  // namespace fovea::passes
