#include "engine/passes/deferred_frame.hpp"

namespace fovea::passes {

std::vector<gpu::ShaderProgramDesc> deferredShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs = gbufferShaderPrograms();
  for (auto& more : {lightingShaderPrograms(), compositeShaderPrograms()})
    programs.insert(programs.end(), more.begin(), more.end());
  programs.push_back(autoExposureProgram());
  return programs;
}

core::Result<DeferredFrameOutputs> addDeferredFrame(graph::RenderGraph& graph,
                                                    gpu::ShaderLibrary& shaders,
                                                    const GBufferInputs& inputs,
                                                    const render::SceneLights& lights,
                                                    const DeferredFrameSettings& settings) {
  DeferredFrameOutputs out;
  // Only the final view reads the lit image; the G-buffer writes what this
  // frame's view reads (and the lighting pass is added only when it is shown).
  const CompositeView view = settings.composite.view;
  const bool lit = view == CompositeView::final;
  GBufferSettings gbufferSettings = settings.gbuffer;
  if (!lit) {
    gbufferSettings.targets =
        view == CompositeView::albedo ? GBufferTargets::noSpecular : GBufferTargets::geometry;
  } else if (!settings.lighting.specular && gbufferSettings.targets == GBufferTargets::all) {
    gbufferSettings.targets = GBufferTargets::noSpecular;
  }
  auto gbuffer = addGBufferPass(graph, shaders, inputs, gbufferSettings);
  if (!gbuffer) return std::unexpected(gbuffer.error());
  out.gbuffer = *gbuffer;

  auto ao = addGdSsaoPass(graph, shaders,
                          {.depth = out.gbuffer.depth,
                           .normals = out.gbuffer.normals,
                           .projection = inputs.projection,
                           .gaze = settings.gaze,
                           .display = settings.display,
                           .view = inputs.view,
                           .history = settings.aoHistory},
                          settings.ao);
  if (!ao) return std::unexpected(ao.error());
  out.aoRaw = ao->aoRaw;
  out.ao = ao->ao;
  out.samples = ao->samples;
  out.rateTiles = ao->rateTiles;
  out.rateTileSizePx = ao->rateTileSizePx;
  out.rateTileClasses = ao->rateTileClasses;
  out.aoHistoryWeight = ao->historyWeight;
  out.effectiveAo = ao->effectiveMode;
  out.aoTemporalCap = ao->temporalCap;
  out.budget = ao->budget;

  if (lit) {
    LightingInputs lighting{.depth = out.gbuffer.depth,
                            .normals = out.gbuffer.normals,
                            .albedo = out.gbuffer.albedo,
                            .specular = out.gbuffer.specular,
                            .ao = out.ao,
                            .projection = inputs.projection,
                            .lights = lights,
                            .aoIntensity = settings.ao.intensity};
    auto added = addLightingPass(graph, shaders, lighting, settings.lighting);
    if (!added) return std::unexpected(added.error());
    out.lit = added->lit;
    out.lightTiles = added->tiles;
    if (!settings.composite.exposure) {
      auto exposure = addAutoExposurePass(graph, shaders, out.lit, settings.composite.autoExposure);
      if (!exposure) return std::unexpected(exposure.error());
      out.exposure = *exposure;
    }
  }

  CompositeInputs composite{.lit = out.lit,
                            .ao = out.ao,
                            .aoRaw = out.aoRaw,
                            .normals = out.gbuffer.normals,
                            .depth = out.gbuffer.depth,
                            .albedo = out.gbuffer.albedo,
                            .exposure = out.exposure,
                            .nearM = inputs.projection[3][2]};
  auto display = addCompositePass(graph, shaders, composite, settings.composite);
  if (!display) return std::unexpected(display.error());
  out.display = display->display;
  return out;
}

}  // namespace fovea::passes
