#include "engine/passes/composite.hpp"

#include <cmath>
#include <memory>

#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"

namespace fovea::passes {
namespace {

// The VIEW define of shaders/composite.frag; ao and ao-raw share one program.
int viewDefine(CompositeView view) {
  switch (view) {
    case CompositeView::final: return 0;
    case CompositeView::ao:
    case CompositeView::aoRaw: return 1;
    case CompositeView::normals: return 2;
    case CompositeView::depth: return 3;
    case CompositeView::albedo: return 4;
  }
  return 0;
}

}  // namespace

const char* compositeViewName(CompositeView view) {
  switch (view) {
    case CompositeView::final: return "final";
    case CompositeView::ao: return "ao";
    case CompositeView::aoRaw: return "ao-raw";
    case CompositeView::normals: return "normals";
    case CompositeView::depth: return "depth";
    case CompositeView::albedo: return "albedo";
  }
  return "?";
}

std::optional<CompositeView> parseCompositeView(std::string_view name) {
  for (CompositeView view : allCompositeViews)
    if (name == compositeViewName(view)) return view;
  return std::nullopt;
}

gpu::ShaderProgramDesc compositeProgram(CompositeView view, bool autoExposure) {
  const bool automatic = view == CompositeView::final && autoExposure;
  return gpu::fullscreenProgram(
      "composite", "composite.frag",
      {{"VIEW", std::to_string(viewDefine(view))}, {"AUTO_EXPOSURE", automatic ? "1" : "0"}});
}

std::vector<gpu::ShaderProgramDesc> compositeShaderPrograms() {
  std::vector<gpu::ShaderProgramDesc> programs;
  for (CompositeView view : allCompositeViews)
    if (view != CompositeView::aoRaw) programs.push_back(compositeProgram(view));
  programs.push_back(compositeProgram(CompositeView::final, /*autoExposure=*/true));
  return programs;
}

core::Result<CompositeOutputs> addCompositePass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const CompositeInputs& inputs,
                                                const CompositeSettings& settings) {
  graph::Texture source;
  const char* needs = "";
  switch (settings.view) {
    case CompositeView::final: source = inputs.lit, needs = "the lit image"; break;
    case CompositeView::ao: source = inputs.ao, needs = "an AO texture, and AO is off"; break;
    case CompositeView::aoRaw:
      source = inputs.aoRaw, needs = "an unblurred AO texture, and AO is off";
      break;
    case CompositeView::normals: source = inputs.normals, needs = "the normals"; break;
    case CompositeView::depth: source = inputs.depth, needs = "the depth"; break;
    case CompositeView::albedo: source = inputs.albedo, needs = "the albedo"; break;
  }
  if (!source.valid())
    return core::fail("composite: view '", compositeViewName(settings.view), "' needs ", needs);
  const bool automatic = settings.view == CompositeView::final && !settings.exposure;
  if (settings.exposure && (!(*settings.exposure > 0.0f) || !std::isfinite(*settings.exposure)))
    return core::fail("composite: exposure must be a positive number, found ", *settings.exposure);
  if (automatic && !inputs.exposure.valid())
    return core::fail(
        "composite: automatic exposure needs the auto-exposure pass's texture "
        "(CompositeInputs::exposure), or set a fixed exposure");
  if (!(settings.depthScaleM > 0.0f) || !std::isfinite(settings.depthScaleM))
    return core::fail("composite: depth scale must be a positive number of metres, found ",
                      settings.depthScaleM);
  auto program = shaders.program(compositeProgram(settings.view, automatic));
  if (!program) return std::unexpected(program.error());

  struct Data {
    graph::Texture source, exposure, display;
  };
  const auto& data = graph.addPass<Data>(
      "composite", graph::PassKind::composite,
      [&](graph::PassBuilder& b, Data& d) {
        d.source = b.read(source, {.outputSize = true});  // fetched texel for texel
        if (automatic) d.exposure = b.read(inputs.exposure);
        d.display = b.write(
            b.create("display", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba8)));
      },
      [program = *program, exposure = settings.exposure.value_or(1.0f),
       depthScale = settings.depthScaleM,
       near = inputs.nearM](const Data& d, graph::PassResources& r) {
        r.framebuffer({d.display}).bind();
        glBindTextureUnit(0, r.texture(d.source).id());
        if (d.exposure.valid()) glBindTextureUnit(1, r.texture(d.exposure).id());
        program->use();
        program->set("exposure", exposure);  // unused with AUTO_EXPOSURE
        program->set("nearM", near);
        program->set("depthScale", depthScale);
        r.drawFullscreenTriangle();
      });
  return CompositeOutputs{data.display};
}

core::Result<graph::Texture> addGrayViewPass(graph::RenderGraph& graph, gpu::ShaderLibrary& shaders,
                                             graph::Texture gray) {
  CompositeInputs inputs{.lit = {},
                         .ao = gray,
                         .aoRaw = {},
                         .normals = {},
                         .depth = {},
                         .albedo = {},
                         .exposure = {},
                         .nearM = 0.05f};
  CompositeSettings settings;
  settings.view = CompositeView::ao;
  auto shown = addCompositePass(graph, shaders, inputs, settings);
  if (!shown) return std::unexpected(shown.error());
  return shown->display;
}

}  // namespace fovea::passes
