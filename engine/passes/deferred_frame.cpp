#include "engine/passes/deferred_frame.hpp"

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
                                                    const render::SceneLights& lights,
                                                    const DeferredFrameSettings& settings) {
  DeferredFrameOutputs out;
  auto gbuffer = addGBufferPass(graph, shaders, inputs, settings.gbuffer);
  if (!gbuffer) return std::unexpected(gbuffer.error());
  out.gbuffer = *gbuffer;

  auto ao = addGdSsaoPass(graph, shaders,
                          {.depth = out.gbuffer.depth,
                           .normals = out.gbuffer.normals,
                           .projection = inputs.projection,
                           .gaze = settings.gaze,
                           .display = settings.display},
                          settings.ao);
  if (!ao) return std::unexpected(ao.error());
  out.aoRaw = ao->aoRaw;
  out.ao = ao->ao;
  out.samples = ao->samples;
  out.effectiveAo = ao->effectiveMode;
  out.budget = ao->budget;

  LightingInputs lighting{.depth = out.gbuffer.depth,
                          .normals = out.gbuffer.normals,
                          .albedo = out.gbuffer.albedo,
                          .specular = out.gbuffer.specular,
                          .ao = out.ao,
                          .projection = inputs.projection,
                          .lights = lights};
  auto lit = addLightingPass(graph, shaders, lighting, settings.lighting);
  if (!lit) return std::unexpected(lit.error());
  out.lit = lit->lit;

  CompositeInputs composite{.lit = out.lit,
                            .ao = out.ao,
                            .aoRaw = out.aoRaw,
                            .normals = out.gbuffer.normals,
                            .depth = out.gbuffer.depth,
                            .albedo = out.gbuffer.albedo,
                            .nearM = inputs.projection[3][2]};
  auto display = addCompositePass(graph, shaders, composite, settings.composite);
  if (!display) return std::unexpected(display.error());
  out.display = display->display;
  return out;
}

}  // namespace fovea::passes
